//! `FUNCTION` terms: an [`FnExpr`] compiled into a small postfix program.
//!
//! The program runs on a fixed-size stack array, so evaluating it never
//! allocates. Variable names resolve at compile time to slots: `x` (the
//! argument the term is evaluated at, as in fuzzylite), an input's value or an
//! output's current value (fuzzylite's `Function` reads `getValue()` of every
//! engine variable).
//!
//! Built-in functions are fuzzylite 6's: `abs fabs acos asin atan ceil cos cosh
//! exp floor log log10 round sin sinh sqrt tan tanh log1p acosh asinh atanh`
//! (one argument) and `pow atan2 fmod min max gt ge eq neq le lt` (two).
//! Comparisons return 1 or 0 and use fuzzylite's 1e-6 tolerance.

use super::error::EngineError;
use super::norms::{fl_max, fl_min, is_eq, is_ge, is_gt, is_le, is_lt};
use crate::model::{BinOp, FnExpr};

/// Maximum evaluation stack depth of a compiled expression.
pub(crate) const MAX_DEPTH: usize = 32;

/// Where a variable's value comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Slot {
    /// The argument `x`.
    Arg,
    /// Input variable by index.
    Input(usize),
    /// Defuzzified variable by index (its current value).
    Output(usize),
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Fn1 {
    Abs,
    Acos,
    Asin,
    Atan,
    Ceil,
    Cos,
    Cosh,
    Exp,
    Floor,
    Log,
    Log10,
    Round,
    Sin,
    Sinh,
    Sqrt,
    Tan,
    Tanh,
    Log1p,
    Acosh,
    Asinh,
    Atanh,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Fn2 {
    Pow,
    Atan2,
    Fmod,
    Min,
    Max,
    Gt,
    Ge,
    Eq,
    Neq,
    Le,
    Lt,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Op {
    Num(f64),
    Var(Slot),
    Neg,
    Bin(BinOp),
    Call1(Fn1),
    Call2(Fn2),
}

/// A compiled expression.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Program {
    ops: Vec<Op>,
}

/// Values a program can read.
pub(crate) struct Env<'a> {
    pub x: f64,
    pub inputs: &'a [f64],
    pub outputs: &'a [f64],
}

impl Program {
    /// Compiles `expr`; `resolve` maps a variable name to its slot.
    pub(crate) fn compile(
        expr: &FnExpr,
        text: &str,
        resolve: &dyn Fn(&str) -> Option<Slot>,
    ) -> Result<Program, EngineError> {
        let mut ops = Vec::new();
        emit(expr, text, resolve, &mut ops)?;
        // Check the stack depth once so that evaluation can use a fixed array.
        let mut depth = 0usize;
        let mut max_depth = 0usize;
        for op in &ops {
            match op {
                Op::Num(_) | Op::Var(_) => depth += 1,
                Op::Neg | Op::Call1(_) => {}
                Op::Bin(_) | Op::Call2(_) => depth -= 1,
            }
            max_depth = max_depth.max(depth);
        }
        if max_depth > MAX_DEPTH {
            return Err(EngineError::Unsupported(format!(
                "the expression `{text}` nests deeper than {MAX_DEPTH} levels"
            )));
        }
        Ok(Program { ops })
    }

    /// Evaluates the program.
    pub(crate) fn eval(&self, env: &Env<'_>) -> f64 {
        let mut stack = [0.0f64; MAX_DEPTH];
        let mut sp = 0usize;
        for op in &self.ops {
            match *op {
                Op::Num(v) => {
                    stack[sp] = v;
                    sp += 1;
                }
                Op::Var(slot) => {
                    stack[sp] = match slot {
                        Slot::Arg => env.x,
                        Slot::Input(i) => env.inputs[i],
                        Slot::Output(i) => env.outputs[i],
                    };
                    sp += 1;
                }
                Op::Neg => stack[sp - 1] = -stack[sp - 1],
                Op::Call1(f) => stack[sp - 1] = call1(f, stack[sp - 1]),
                Op::Bin(b) => {
                    sp -= 1;
                    let (l, r) = (stack[sp - 1], stack[sp]);
                    stack[sp - 1] = match b {
                        BinOp::Add => l + r,
                        BinOp::Sub => l - r,
                        BinOp::Mul => l * r,
                        BinOp::Div => l / r,
                        BinOp::Pow => l.powf(r),
                        BinOp::Rem => l % r,
                    };
                }
                Op::Call2(f) => {
                    sp -= 1;
                    let (l, r) = (stack[sp - 1], stack[sp]);
                    stack[sp - 1] = call2(f, l, r);
                }
            }
        }
        if sp == 0 {
            f64::NAN
        } else {
            stack[sp - 1]
        }
    }
}

fn emit(
    expr: &FnExpr,
    text: &str,
    resolve: &dyn Fn(&str) -> Option<Slot>,
    ops: &mut Vec<Op>,
) -> Result<(), EngineError> {
    match expr {
        FnExpr::Number(v) => ops.push(Op::Num(*v)),
        FnExpr::Var(name) => match resolve(name) {
            Some(slot) => ops.push(Op::Var(slot)),
            None => match name.as_str() {
                "pi" => ops.push(Op::Num(std::f64::consts::PI)),
                "e" => ops.push(Op::Num(std::f64::consts::E)),
                _ => {
                    return Err(EngineError::Unsupported(format!(
                        "the expression `{text}` uses `{name}`, which is neither `x` nor a variable of the block"
                    )))
                }
            },
        },
        FnExpr::Neg(inner) => {
            emit(inner, text, resolve, ops)?;
            ops.push(Op::Neg);
        }
        FnExpr::Binary(op, l, r) => {
            emit(l, text, resolve, ops)?;
            emit(r, text, resolve, ops)?;
            ops.push(Op::Bin(*op));
        }
        FnExpr::Call(name, args) => {
            let f1 = match name.as_str() {
                "abs" | "fabs" => Some(Fn1::Abs),
                "acos" => Some(Fn1::Acos),
                "asin" => Some(Fn1::Asin),
                "atan" => Some(Fn1::Atan),
                "ceil" => Some(Fn1::Ceil),
                "cos" => Some(Fn1::Cos),
                "cosh" => Some(Fn1::Cosh),
                "exp" => Some(Fn1::Exp),
                "floor" => Some(Fn1::Floor),
                "log" | "ln" => Some(Fn1::Log),
                "log10" => Some(Fn1::Log10),
                "round" => Some(Fn1::Round),
                "sin" => Some(Fn1::Sin),
                "sinh" => Some(Fn1::Sinh),
                "sqrt" => Some(Fn1::Sqrt),
                "tan" => Some(Fn1::Tan),
                "tanh" => Some(Fn1::Tanh),
                "log1p" => Some(Fn1::Log1p),
                "acosh" => Some(Fn1::Acosh),
                "asinh" => Some(Fn1::Asinh),
                "atanh" => Some(Fn1::Atanh),
                _ => None,
            };
            let f2 = match name.as_str() {
                "pow" => Some(Fn2::Pow),
                "atan2" => Some(Fn2::Atan2),
                "fmod" => Some(Fn2::Fmod),
                "min" => Some(Fn2::Min),
                "max" => Some(Fn2::Max),
                "gt" => Some(Fn2::Gt),
                "ge" => Some(Fn2::Ge),
                "eq" => Some(Fn2::Eq),
                "neq" => Some(Fn2::Neq),
                "le" => Some(Fn2::Le),
                "lt" => Some(Fn2::Lt),
                _ => None,
            };
            let want = if f1.is_some() {
                1
            } else if f2.is_some() {
                2
            } else {
                return Err(EngineError::Unsupported(format!(
                    "the expression `{text}` calls the unknown function `{name}`"
                )));
            };
            if args.len() != want {
                return Err(EngineError::Unsupported(format!(
                    "the expression `{text}` calls `{name}` with {} argument(s); it takes {want}",
                    args.len()
                )));
            }
            for a in args {
                emit(a, text, resolve, ops)?;
            }
            ops.push(match (f1, f2) {
                (Some(f), _) => Op::Call1(f),
                (_, Some(f)) => Op::Call2(f),
                _ => unreachable!("checked above"),
            });
        }
    }
    Ok(())
}

fn call1(f: Fn1, x: f64) -> f64 {
    match f {
        Fn1::Abs => x.abs(),
        Fn1::Acos => x.acos(),
        Fn1::Asin => x.asin(),
        Fn1::Atan => x.atan(),
        Fn1::Ceil => x.ceil(),
        Fn1::Cos => x.cos(),
        Fn1::Cosh => x.cosh(),
        Fn1::Exp => x.exp(),
        Fn1::Floor => x.floor(),
        Fn1::Log => x.ln(),
        Fn1::Log10 => x.log10(),
        // fuzzylite Op::round: half away from zero.
        Fn1::Round => {
            if x > 0.0 {
                (x + 0.5).floor()
            } else {
                (x - 0.5).ceil()
            }
        }
        Fn1::Sin => x.sin(),
        Fn1::Sinh => x.sinh(),
        Fn1::Sqrt => x.sqrt(),
        Fn1::Tan => x.tan(),
        Fn1::Tanh => x.tanh(),
        Fn1::Log1p => x.ln_1p(),
        Fn1::Acosh => x.acosh(),
        Fn1::Asinh => x.asinh(),
        Fn1::Atanh => x.atanh(),
    }
}

fn call2(f: Fn2, a: f64, b: f64) -> f64 {
    let bool01 = |c: bool| if c { 1.0 } else { 0.0 };
    match f {
        Fn2::Pow => a.powf(b),
        Fn2::Atan2 => a.atan2(b),
        Fn2::Fmod => a % b,
        Fn2::Min => fl_min(a, b),
        Fn2::Max => fl_max(a, b),
        Fn2::Gt => bool01(is_gt(a, b)),
        Fn2::Ge => bool01(is_ge(a, b)),
        Fn2::Eq => bool01(is_eq(a, b)),
        Fn2::Neq => bool01(!is_eq(a, b)),
        Fn2::Le => bool01(is_le(a, b)),
        Fn2::Lt => bool01(is_lt(a, b)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn var(n: &str) -> Box<FnExpr> {
        Box::new(FnExpr::Var(n.into()))
    }
    fn num(v: f64) -> Box<FnExpr> {
        Box::new(FnExpr::Number(v))
    }

    #[test]
    fn evaluates_arithmetic_and_calls() {
        // 2 * a + sin(x) - max(b, 3) ^ 2 / 9
        let e = FnExpr::Binary(
            BinOp::Sub,
            Box::new(FnExpr::Binary(
                BinOp::Add,
                Box::new(FnExpr::Binary(BinOp::Mul, num(2.0), var("a"))),
                Box::new(FnExpr::Call("sin".into(), vec![FnExpr::Var("x".into())])),
            )),
            Box::new(FnExpr::Binary(
                BinOp::Div,
                Box::new(FnExpr::Binary(
                    BinOp::Pow,
                    Box::new(FnExpr::Call(
                        "max".into(),
                        vec![FnExpr::Var("b".into()), FnExpr::Number(3.0)],
                    )),
                    num(2.0),
                )),
                num(9.0),
            )),
        );
        let resolve = |n: &str| match n {
            "x" => Some(Slot::Arg),
            "a" => Some(Slot::Input(0)),
            "b" => Some(Slot::Output(0)),
            _ => None,
        };
        let p = Program::compile(&e, "t", &resolve).unwrap();
        let env = Env {
            x: 0.5,
            inputs: &[1.5],
            outputs: &[6.0],
        };
        let want = 2.0 * 1.5 + 0.5f64.sin() - 36.0 / 9.0;
        assert!((p.eval(&env) - want).abs() < 1e-15);
    }

    #[test]
    fn rejects_unknown_names() {
        let resolve = |_: &str| None;
        let e = FnExpr::Var("nope".into());
        assert!(Program::compile(&e, "nope", &resolve).is_err());
        let e = FnExpr::Call("frob".into(), vec![]);
        assert!(Program::compile(&e, "frob()", &resolve).is_err());
        let e = FnExpr::Call("sin".into(), vec![]);
        assert!(Program::compile(&e, "sin()", &resolve).is_err());
    }

    #[test]
    fn fuzzylite_round_and_comparisons() {
        assert_eq!(call1(Fn1::Round, 2.5), 3.0);
        assert_eq!(call1(Fn1::Round, -2.5), -3.0);
        assert_eq!(call2(Fn2::Eq, 1.0, 1.0 + 1e-7), 1.0);
        assert_eq!(call2(Fn2::Gt, 2.0, 1.0), 1.0);
    }
}
