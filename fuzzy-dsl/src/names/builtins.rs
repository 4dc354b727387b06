//! The IEC types a declaration may name and the functions a `FUNCTION` term may call.

/// IEC 61131-3 elementary types accepted in declarations.
pub const TYPES: &[&str] = &[
    "REAL", "LREAL", "SINT", "INT", "DINT", "LINT", "USINT", "UINT", "UDINT", "ULINT", "BOOL",
    "BYTE", "WORD", "DWORD", "LWORD",
];

/// Functions usable in FUNCTION expressions (jFuzzyLogic and fuzzylite), with arity.
pub const FUNCTIONS: &[(&str, usize)] = &[
    ("abs", 1),
    ("fabs", 1),
    ("exp", 1),
    ("ln", 1),
    ("log", 1),
    ("log10", 1),
    ("log1p", 1),
    ("sin", 1),
    ("cos", 1),
    ("tan", 1),
    ("asin", 1),
    ("acos", 1),
    ("atan", 1),
    ("sinh", 1),
    ("cosh", 1),
    ("tanh", 1),
    ("asinh", 1),
    ("acosh", 1),
    ("atanh", 1),
    ("sqrt", 1),
    ("ceil", 1),
    ("floor", 1),
    ("round", 1),
    ("pow", 2),
    ("atan2", 2),
    ("fmod", 2),
    ("min", 2),
    ("max", 2),
    ("gt", 2),
    ("ge", 2),
    ("eq", 2),
    ("neq", 2),
    ("le", 2),
    ("lt", 2),
];

/// The functions fuzzylite 6's `Function` term knows (its `FunctionFactory`).
pub const FUZZYLITE_FUNCTIONS: &[&str] = &[
    "gt", "ge", "eq", "neq", "le", "lt", "min", "max", "acos", "asin", "atan", "ceil", "cos",
    "cosh", "exp", "abs", "fabs", "floor", "log", "log10", "round", "sin", "sinh", "sqrt", "tan",
    "tanh", "log1p", "acosh", "asinh", "atanh", "pow", "atan2", "fmod", "expm1",
];
