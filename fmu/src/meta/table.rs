//! Declarative variable tables: each model lists its variables once, as a static
//! slice of [`VarDecl`]s (usually through [`crate::variables!`], which also
//! numbers the value references). The table is read by
//!
//! * [`resolve`], which makes the [`Variable`]s of the model's `ModelInfo`: the C
//!   ABI's type and permission checks and the packaging's XML both use those;
//! * [`write_outputs`], which evaluates every output's getter on the model's
//!   current view and stores the results: the values `fmi2Get*` returns.
//!
//! A new output is one line: name, type (by its getter), unit, description.

use super::types::{Causality, TextFormat, Value, VarType, Variability, Vr};
use super::variable::Variable;
use crate::values::Values;

/// A start value as it can be written in a `static` table.
#[derive(Debug, Clone, Copy)]
pub enum Start {
    /// No start value (outputs, `initial="calculated"`).
    None,
    /// A Real.
    Real(f64),
    /// An Integer.
    Integer(i32),
    /// A Boolean.
    Boolean(bool),
    /// A String.
    String(&'static str),
    /// Computed when the table is resolved (defaults taken from a scenario file).
    Computed(fn() -> Value),
}

impl Start {
    fn value(self) -> Option<Value> {
        match self {
            Start::None => None,
            Start::Real(x) => Some(Value::Real(x)),
            Start::Integer(i) => Some(Value::Integer(i)),
            Start::Boolean(b) => Some(Value::Boolean(b)),
            Start::String(s) => Some(Value::String(s.to_string())),
            Start::Computed(f) => Some(f()),
        }
    }
}

/// How an output is read from the model's view `S` (the getter fixes its type).
pub enum Get<S> {
    /// Not an output: parameters and inputs live in the value store.
    None,
    /// A Real output.
    Real(fn(&S) -> f64),
    /// An Integer output.
    Integer(fn(&S) -> i32),
    /// A Boolean output.
    Boolean(fn(&S) -> bool),
}

/// One declared variable of a model whose outputs are read from a view `S`.
pub struct VarDecl<S> {
    /// Name (structured names like `leader.x` are allowed).
    pub name: &'static str,
    /// Base type.
    pub ty: VarType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// Start value.
    pub start: Start,
    /// Unit declared in UnitDefinitions.
    pub unit: Option<&'static str>,
    /// Human description.
    pub description: &'static str,
    /// For outputs: the inputs they depend on directly.
    pub depends_on: &'static [Vr],
    /// For outputs: the getter.
    pub get: Get<S>,
    /// Smallest allowed value (Real and Integer).
    pub min: Option<f64>,
    /// Largest allowed value (Real and Integer).
    pub max: Option<f64>,
    /// For Strings: the form the text must have.
    pub format: Option<TextFormat>,
}

impl<S> VarDecl<S> {
    const fn new(
        name: &'static str,
        ty: VarType,
        causality: Causality,
        start: Start,
        get: Get<S>,
    ) -> Self {
        let variability = causality.default_variability(ty);
        VarDecl {
            name,
            ty,
            causality,
            variability,
            start,
            unit: None,
            description: "",
            depends_on: &[],
            get,
            min: None,
            max: None,
            format: None,
        }
    }

    const fn start_type(start: Start) -> VarType {
        match start {
            Start::Integer(_) => VarType::Integer,
            Start::Boolean(_) => VarType::Boolean,
            Start::String(_) => VarType::String,
            Start::None | Start::Real(_) | Start::Computed(_) => VarType::Real,
        }
    }

    /// A fixed Real, Integer, Boolean or String parameter (the start fixes the type).
    pub const fn parameter(name: &'static str, start: Start) -> Self {
        Self::new(
            name,
            Self::start_type(start),
            Causality::Parameter,
            start,
            Get::None,
        )
    }

    /// A String parameter whose start is computed.
    pub const fn string_parameter(name: &'static str, start: fn() -> Value) -> Self {
        Self::new(
            name,
            VarType::String,
            Causality::Parameter,
            Start::Computed(start),
            Get::None,
        )
    }

    /// An input with its start value (continuous for Reals, discrete otherwise).
    pub const fn input(name: &'static str, start: Start) -> Self {
        Self::new(
            name,
            Self::start_type(start),
            Causality::Input,
            start,
            Get::None,
        )
    }

    /// A Real output.
    pub const fn real(name: &'static str, get: fn(&S) -> f64) -> Self {
        Self::new(
            name,
            VarType::Real,
            Causality::Output,
            Start::None,
            Get::Real(get),
        )
    }

    /// An Integer output.
    pub const fn integer(name: &'static str, get: fn(&S) -> i32) -> Self {
        Self::new(
            name,
            VarType::Integer,
            Causality::Output,
            Start::None,
            Get::Integer(get),
        )
    }

    /// A Boolean output.
    pub const fn boolean(name: &'static str, get: fn(&S) -> bool) -> Self {
        Self::new(
            name,
            VarType::Boolean,
            Causality::Output,
            Start::None,
            Get::Boolean(get),
        )
    }

    /// Sets the unit.
    pub const fn unit(mut self, unit: &'static str) -> Self {
        self.unit = Some(unit);
        self
    }

    /// Sets the description.
    pub const fn doc(mut self, text: &'static str) -> Self {
        self.description = text;
        self
    }

    /// Declares the inputs this output depends on directly.
    pub const fn depends(mut self, inputs: &'static [Vr]) -> Self {
        self.depends_on = inputs;
        self
    }

    /// Sets the allowed range `min ..= max` (Real and Integer variables):
    /// `min`/`max` in the XML, and `fmi2Set*` refuses values outside it.
    pub const fn range(mut self, min: f64, max: f64) -> Self {
        self.min = Some(min);
        self.max = Some(max);
        self
    }

    /// Sets the form a String variable's text must have (checked by `fmi2SetString`).
    pub const fn format(mut self, format: TextFormat) -> Self {
        self.format = Some(format);
        self
    }

    /// The resolved variable at value reference `vr`, named `name`.
    pub fn variable(&self, vr: Vr, name: String, description: String) -> Variable {
        let initial = self.causality.default_initial();
        Variable {
            vr,
            name,
            ty: self.ty,
            causality: self.causality,
            variability: self.variability,
            initial,
            start: self.start.value(),
            unit: self.unit.map(str::to_string),
            description,
            depends_on: self.depends_on.to_vec(),
            min: self.min,
            max: self.max,
            format: self.format,
        }
    }
}

/// The variables of `table`, with value references from 0 in table order.
pub fn resolve<S>(table: &[VarDecl<S>]) -> Vec<Variable> {
    table
        .iter()
        .enumerate()
        .map(|(i, d)| d.variable(i as Vr, d.name.to_string(), d.description.to_string()))
        .collect()
}

/// Stores the outputs of `table` (whose first variable has value reference
/// `base`) read from `view`.
pub fn write_outputs<S>(table: &[VarDecl<S>], base: Vr, view: &S, values: &mut Values) {
    for (i, d) in table.iter().enumerate() {
        let vr = base + i as Vr;
        match d.get {
            Get::None => {}
            Get::Real(f) => values.set_real(vr, f(view)),
            Get::Integer(f) => values.set_integer(vr, f(view)),
            Get::Boolean(f) => values.set_boolean(vr, f(view)),
        }
    }
}

/// Declares a model's variable table and numbers its value references.
///
/// ```
/// use fmu::meta::{Start, VarDecl};
/// pub struct View {
///     x: f64,
/// }
/// fmu::variables! {
///     /// The variables.
///     pub static VARIABLES: [VarDecl<View>], vr {
///         X0 = parameter("x0", Start::Real(0.0)).unit("cm").doc("Start x"),
///         X = real("x", |v| v.x).unit("cm").doc("Position x").depends(&[X0]),
///     }
/// }
/// assert_eq!((vr::X0, vr::X), (0, 1));
/// assert_eq!(VARIABLES[1].name, "x");
/// ```
///
/// Each entry is `NAME = constructor(args).builder(args)...`, with the
/// constructors and builders of [`VarDecl`]; the entries may name the value
/// references (`depends(&[X0])`). It expands to `mod vr { pub const X0: Vr = 0; … }`
/// and the static slice.
#[macro_export]
macro_rules! variables {
    (
        $(#[$meta:meta])*
        $vis:vis static $table:ident: [$decl:ty], $vrmod:ident {
            $( $id:ident = $ctor:ident ( $($args:tt)* ) $( . $m:ident ( $($margs:tt)* ) )* ),* $(,)?
        }
    ) => {
        /// Value references, numbered in table order.
        $vis mod $vrmod {
            #[allow(clippy::upper_case_acronyms, non_camel_case_types, dead_code)]
            #[repr(u32)]
            enum Index { $($id),* }
            $(
                #[doc = concat!("The value reference of `", stringify!($id), "`.")]
                pub const $id: $crate::meta::types::Vr = Index::$id as $crate::meta::types::Vr;
            )*
        }
        $(#[$meta])*
        $vis static $table: &[$decl] = {
            #[allow(unused_imports)]
            use $vrmod::*;
            &[$( <$decl>::$ctor($($args)*) $( .$m($($margs)*) )* ),*]
        };
    };
}
