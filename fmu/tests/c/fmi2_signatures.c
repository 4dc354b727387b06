/*
 * Compile-time check of libfmu's exports against the FMI 2.0 standard.
 *
 * The function types below are transcribed from fmi2FunctionTypes.h of the
 * FMI 2.0 specification (section 2.1.2 and 4.2); the base types from
 * fmi2TypesPlatform.h. Every export of the generated header is assigned to a
 * pointer of its standard type, so a wrong parameter count, order or type fails
 * to compile (gcc -Werror=incompatible-pointer-types).
 */
#include <stddef.h>
#include "fmu.h"

#define SAME(T, U) _Static_assert(_Generic((T *)0, U *: 1, default: 0), #T " must be " #U)

/* fmi2TypesPlatform.h */
SAME(fmi2Component, void *);
SAME(fmi2ComponentEnvironment, void *);
SAME(fmi2FMUstate, void *);
SAME(fmi2ValueReference, unsigned int);
SAME(fmi2Real, double);
SAME(fmi2Integer, int);
SAME(fmi2Boolean, int);
SAME(fmi2Char, char);
SAME(fmi2String, const fmi2Char *);
SAME(fmi2Byte, char);

/* fmi2FunctionTypes.h: the enums and their values. */
typedef enum { s_fmi2OK, s_fmi2Warning, s_fmi2Discard, s_fmi2Error, s_fmi2Fatal, s_fmi2Pending } spec_fmi2Status;
typedef enum { s_fmi2ModelExchange, s_fmi2CoSimulation } spec_fmi2Type;
typedef enum { s_fmi2DoStepStatus, s_fmi2PendingStatus, s_fmi2LastSuccessfulTime, s_fmi2Terminated } spec_fmi2StatusKind;
_Static_assert(sizeof(fmi2Status) == sizeof(spec_fmi2Status), "fmi2Status size");
_Static_assert(sizeof(fmi2Type) == sizeof(spec_fmi2Type), "fmi2Type size");
_Static_assert(sizeof(fmi2StatusKind) == sizeof(spec_fmi2StatusKind), "fmi2StatusKind size");
_Static_assert((int)fmi2Status_Ok == (int)s_fmi2OK && (int)fmi2Status_Warning == (int)s_fmi2Warning &&
               (int)fmi2Status_Discard == (int)s_fmi2Discard && (int)fmi2Status_Error == (int)s_fmi2Error &&
               (int)fmi2Status_Fatal == (int)s_fmi2Fatal && (int)fmi2Status_Pending == (int)s_fmi2Pending,
               "fmi2Status values");

/* fmi2CallbackFunctions: same members, same layout. */
typedef void (*spec_fmi2CallbackLogger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
typedef void *(*spec_fmi2CallbackAllocateMemory)(size_t, size_t);
typedef void (*spec_fmi2CallbackFreeMemory)(void *);
typedef void (*spec_fmi2StepFinished)(fmi2ComponentEnvironment, fmi2Status);
typedef struct {
    const spec_fmi2CallbackLogger logger;
    const spec_fmi2CallbackAllocateMemory allocateMemory;
    const spec_fmi2CallbackFreeMemory freeMemory;
    const spec_fmi2StepFinished stepFinished;
    const fmi2ComponentEnvironment componentEnvironment;
} spec_fmi2CallbackFunctions;
SAME(fmi2CallbackLogger, spec_fmi2CallbackLogger);
SAME(fmi2CallbackAllocateMemory, spec_fmi2CallbackAllocateMemory);
SAME(fmi2CallbackFreeMemory, spec_fmi2CallbackFreeMemory);
SAME(fmi2StepFinished, spec_fmi2StepFinished);
_Static_assert(sizeof(fmi2CallbackFunctions) == sizeof(spec_fmi2CallbackFunctions), "callbacks size");
_Static_assert(offsetof(fmi2CallbackFunctions, logger) == offsetof(spec_fmi2CallbackFunctions, logger), "logger");
_Static_assert(offsetof(fmi2CallbackFunctions, allocate_memory) == offsetof(spec_fmi2CallbackFunctions, allocateMemory), "allocateMemory");
_Static_assert(offsetof(fmi2CallbackFunctions, free_memory) == offsetof(spec_fmi2CallbackFunctions, freeMemory), "freeMemory");
_Static_assert(offsetof(fmi2CallbackFunctions, step_finished) == offsetof(spec_fmi2CallbackFunctions, stepFinished), "stepFinished");
_Static_assert(offsetof(fmi2CallbackFunctions, component_environment) == offsetof(spec_fmi2CallbackFunctions, componentEnvironment), "componentEnvironment");

/* fmi2FunctionTypes.h: common functions. */
typedef const char *fmi2GetTypesPlatformTYPE(void);
typedef const char *fmi2GetVersionTYPE(void);
typedef fmi2Status fmi2SetDebugLoggingTYPE(fmi2Component, fmi2Boolean, size_t, const fmi2String[]);
typedef fmi2Component fmi2InstantiateTYPE(fmi2String, fmi2Type, fmi2String, fmi2String, const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean);
typedef void fmi2FreeInstanceTYPE(fmi2Component);
typedef fmi2Status fmi2SetupExperimentTYPE(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real);
typedef fmi2Status fmi2EnterInitializationModeTYPE(fmi2Component);
typedef fmi2Status fmi2ExitInitializationModeTYPE(fmi2Component);
typedef fmi2Status fmi2TerminateTYPE(fmi2Component);
typedef fmi2Status fmi2ResetTYPE(fmi2Component);
typedef fmi2Status fmi2GetRealTYPE(fmi2Component, const fmi2ValueReference[], size_t, fmi2Real[]);
typedef fmi2Status fmi2GetIntegerTYPE(fmi2Component, const fmi2ValueReference[], size_t, fmi2Integer[]);
typedef fmi2Status fmi2GetBooleanTYPE(fmi2Component, const fmi2ValueReference[], size_t, fmi2Boolean[]);
typedef fmi2Status fmi2GetStringTYPE(fmi2Component, const fmi2ValueReference[], size_t, fmi2String[]);
typedef fmi2Status fmi2SetRealTYPE(fmi2Component, const fmi2ValueReference[], size_t, const fmi2Real[]);
typedef fmi2Status fmi2SetIntegerTYPE(fmi2Component, const fmi2ValueReference[], size_t, const fmi2Integer[]);
typedef fmi2Status fmi2SetBooleanTYPE(fmi2Component, const fmi2ValueReference[], size_t, const fmi2Boolean[]);
typedef fmi2Status fmi2SetStringTYPE(fmi2Component, const fmi2ValueReference[], size_t, const fmi2String[]);
typedef fmi2Status fmi2GetFMUstateTYPE(fmi2Component, fmi2FMUstate *);
typedef fmi2Status fmi2SetFMUstateTYPE(fmi2Component, fmi2FMUstate);
typedef fmi2Status fmi2FreeFMUstateTYPE(fmi2Component, fmi2FMUstate *);
typedef fmi2Status fmi2SerializedFMUstateSizeTYPE(fmi2Component, fmi2FMUstate, size_t *);
typedef fmi2Status fmi2SerializeFMUstateTYPE(fmi2Component, fmi2FMUstate, fmi2Byte[], size_t);
typedef fmi2Status fmi2DeSerializeFMUstateTYPE(fmi2Component, const fmi2Byte[], size_t, fmi2FMUstate *);
typedef fmi2Status fmi2GetDirectionalDerivativeTYPE(fmi2Component, const fmi2ValueReference[], size_t, const fmi2ValueReference[], size_t, const fmi2Real[], fmi2Real[]);
/* Co-simulation functions. */
typedef fmi2Status fmi2SetRealInputDerivativesTYPE(fmi2Component, const fmi2ValueReference[], size_t, const fmi2Integer[], const fmi2Real[]);
typedef fmi2Status fmi2GetRealOutputDerivativesTYPE(fmi2Component, const fmi2ValueReference[], size_t, const fmi2Integer[], fmi2Real[]);
typedef fmi2Status fmi2DoStepTYPE(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
typedef fmi2Status fmi2CancelStepTYPE(fmi2Component);
typedef fmi2Status fmi2GetStatusTYPE(fmi2Component, const fmi2StatusKind, fmi2Status *);
typedef fmi2Status fmi2GetRealStatusTYPE(fmi2Component, const fmi2StatusKind, fmi2Real *);
typedef fmi2Status fmi2GetIntegerStatusTYPE(fmi2Component, const fmi2StatusKind, fmi2Integer *);
typedef fmi2Status fmi2GetBooleanStatusTYPE(fmi2Component, const fmi2StatusKind, fmi2Boolean *);
typedef fmi2Status fmi2GetStringStatusTYPE(fmi2Component, const fmi2StatusKind, fmi2String *);

#define CHECK(F) F##TYPE *const check_##F = &F
CHECK(fmi2GetTypesPlatform);
CHECK(fmi2GetVersion);
CHECK(fmi2SetDebugLogging);
CHECK(fmi2Instantiate);
CHECK(fmi2FreeInstance);
CHECK(fmi2SetupExperiment);
CHECK(fmi2EnterInitializationMode);
CHECK(fmi2ExitInitializationMode);
CHECK(fmi2Terminate);
CHECK(fmi2Reset);
CHECK(fmi2GetReal);
CHECK(fmi2GetInteger);
CHECK(fmi2GetBoolean);
CHECK(fmi2GetString);
CHECK(fmi2SetReal);
CHECK(fmi2SetInteger);
CHECK(fmi2SetBoolean);
CHECK(fmi2SetString);
CHECK(fmi2GetFMUstate);
CHECK(fmi2SetFMUstate);
CHECK(fmi2FreeFMUstate);
CHECK(fmi2SerializedFMUstateSize);
CHECK(fmi2SerializeFMUstate);
CHECK(fmi2DeSerializeFMUstate);
CHECK(fmi2GetDirectionalDerivative);
CHECK(fmi2SetRealInputDerivatives);
CHECK(fmi2GetRealOutputDerivatives);
CHECK(fmi2DoStep);
CHECK(fmi2CancelStep);
CHECK(fmi2GetStatus);
CHECK(fmi2GetRealStatus);
CHECK(fmi2GetIntegerStatus);
CHECK(fmi2GetBooleanStatus);
CHECK(fmi2GetStringStatus);
/* 34 functions: the set fmpy binds for a co-simulation FMU. */
