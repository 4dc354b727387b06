/*
 * The FMI 2.0 logger callback is C-variadic (printf-style), which stable Rust cannot
 * define. This shim is the variadic function the host hands to the FMU: it formats the
 * message with vsnprintf and forwards the finished text to a Rust recorder installed
 * once at start-up through fmihost_install_recorder.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*fmihost_recorder)(void *env, const char *instance, int status,
                                 const char *category, const char *message);

static fmihost_recorder volatile installed_recorder = NULL;

void fmihost_install_recorder(fmihost_recorder recorder) { installed_recorder = recorder; }

void fmihost_logger(void *env, const char *instance, int status, const char *category,
                    const char *format, ...) {
  fmihost_recorder record = installed_recorder;
  char local[1024];
  va_list args;
  va_list retry;
  int needed;

  if (record == NULL) {
    return;
  }
  if (format == NULL) {
    record(env, instance, status, category, NULL);
    return;
  }
  va_start(args, format);
  va_copy(retry, args);
  needed = vsnprintf(local, sizeof local, format, args);
  va_end(args);
  if (needed < 0) {
    record(env, instance, status, category, "<fmihost: message could not be formatted>");
  } else if ((size_t)needed < sizeof local) {
    record(env, instance, status, category, local);
  } else {
    char *heap = malloc((size_t)needed + 1);
    if (heap == NULL) {
      record(env, instance, status, category, local);
    } else {
      vsnprintf(heap, (size_t)needed + 1, format, retry);
      record(env, instance, status, category, heap);
      free(heap);
    }
  }
  va_end(retry);
}
