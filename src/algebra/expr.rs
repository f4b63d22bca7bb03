//! The exact expression syntax of the command-line contract: integers and
//! decimals, `+ - * / ^`, parentheses, `sqrt(...)`, `root(POLY, LO, HI)` and
//! named variables. Parsed once into an [`Expr`], then evaluated into any
//! field that holds the quadratic-tower constants ([`SurdAlgebra`]); every
//! `sqrt` of a constant is found in, or adjoined to, the [`Env`]'s tower.
//!
//! # Examples
//! ```
//! use redimu::algebra::{parse_surd, Tower, Surd, Ring};
//! let mut t = Tower::new();
//! let x = parse_surd("sqrt(2)/2", &mut t).unwrap();
//! assert_eq!((x.clone() * &x).to_string(), "1/2");
//! assert!(parse_surd("sqrt(2", &mut t).unwrap_err().to_string().contains("column"));
//! ```

use super::algebraic::RealAlg;
use super::alpha::Alpha;
use super::budget::{self, Size, WorkMeter};
use super::entry_work::{self, Shape};
use super::error::{AlgebraError, Result};
use super::field::{Field, Ring};
use super::poly::Poly;
use super::ratfunc::RatFunc;
use super::rational::Q;
use super::tower::{Surd, Tower};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::Zero;

/// A parsed expression. `col` fields are 1-based columns for messages.
#[derive(Clone, Debug, PartialEq)]
pub enum Expr {
    /// A rational literal.
    Num(BigRational),
    /// A variable or named constant.
    Var { name: String, col: usize },
    /// −x.
    Neg(Box<Expr>),
    /// x + y.
    Add(Box<Expr>, Box<Expr>),
    /// x − y.
    Sub(Box<Expr>, Box<Expr>),
    /// x·y.
    Mul(Box<Expr>, Box<Expr>),
    /// x/y.
    Div(Box<Expr>, Box<Expr>, usize),
    /// x^k for an integer k; the column of its `^`.
    Pow(Box<Expr>, i64, usize),
    /// √x.
    Sqrt(Box<Expr>, usize),
    /// The only root of a polynomial in x between two rationals, with the
    /// three arguments as written (for messages).
    Root(Box<Expr>, Box<Expr>, Box<Expr>, usize, Box<[String; 3]>),
}

/// The deepest expression tree accepted: parsing, evaluating and dropping
/// an [`Expr`] recurse on its depth, so a pathological input (a million
/// parentheses, or `1+1+…+1` whose tree is a left-deep chain) would
/// overflow the stack instead of being refused.
pub const MAX_DEPTH: usize = budget::MAX_NESTING;

struct Parser<'a> {
    /// One byte a character: ASCII as itself, the minus sign `−` as `-`,
    /// any other character as [`OTHER`]; so `i + 1` is a character column.
    s: &'a [u8],
    /// The characters as written, for messages.
    chars: &'a [char],
    i: usize,
    /// How many nested calls (parentheses, unary signs, sqrt, root) are open.
    nest: usize,
    /// The tree depth of the expression parsed last.
    depth: usize,
}

fn err<T>(col: usize, message: impl Into<String>) -> Result<T> {
    Err(AlgebraError::Parse {
        column: col,
        message: message.into(),
    })
}

impl<'a> Parser<'a> {
    fn ws(&mut self) {
        while self.i < self.s.len() && self.s[self.i].is_ascii_whitespace() {
            self.i += 1;
        }
    }
    fn peek(&mut self) -> Option<u8> {
        self.ws();
        self.s.get(self.i).copied()
    }
    fn col(&self) -> usize {
        self.i + 1
    }
    fn eat(&mut self, c: u8) -> bool {
        if self.peek() == Some(c) {
            self.i += 1;
            true
        } else {
            false
        }
    }
    /// The character at byte `i`, as written, for a message.
    fn shown(&self, i: usize) -> String {
        shown_char(self.chars.get(i).copied().unwrap_or(' '))
    }
    fn expect(&mut self, c: u8) -> Result<()> {
        if self.eat(c) {
            Ok(())
        } else {
            match self.peek() {
                Some(_) => err(
                    self.col(),
                    format!("expected '{}', found {}", c as char, self.shown(self.i)),
                ),
                None => err(self.col(), format!("expected '{}' at the end", c as char)),
            }
        }
    }
    /// Enters one level of recursion, refusing past [`MAX_DEPTH`].
    fn enter(&mut self) -> Result<()> {
        self.nest += 1;
        if self.nest > MAX_DEPTH {
            return err(
                self.col(),
                format!("expression nested deeper than {MAX_DEPTH}"),
            );
        }
        Ok(())
    }
    /// The depth of a binary node whose left operand had depth `left`.
    fn join(&mut self, left: usize, col: usize) -> Result<usize> {
        let d = 1 + left.max(self.depth);
        if d > MAX_DEPTH {
            return err(col, format!("expression nested deeper than {MAX_DEPTH}"));
        }
        Ok(d)
    }
    fn expr(&mut self) -> Result<Expr> {
        let mut e = self.term()?;
        let mut d = self.depth;
        loop {
            let col = self.col();
            if self.eat(b'+') {
                e = Expr::Add(Box::new(e), Box::new(self.term()?));
            } else if self.eat(b'-') {
                e = Expr::Sub(Box::new(e), Box::new(self.term()?));
            } else {
                self.depth = d;
                return Ok(e);
            }
            d = self.join(d, col)?;
        }
    }
    fn term(&mut self) -> Result<Expr> {
        let mut e = self.unary()?;
        let mut d = self.depth;
        loop {
            let col = self.col();
            if self.eat(b'*') {
                e = Expr::Mul(Box::new(e), Box::new(self.unary()?));
            } else if self.peek() == Some(b'/') {
                let col = self.col();
                self.i += 1;
                e = Expr::Div(Box::new(e), Box::new(self.unary()?), col);
            } else {
                self.depth = d;
                return Ok(e);
            }
            d = self.join(d, col)?;
        }
    }
    fn unary(&mut self) -> Result<Expr> {
        if self.eat(b'-') {
            self.enter()?;
            let e = Expr::Neg(Box::new(self.unary()?));
            self.nest -= 1;
            self.depth += 1;
            return Ok(e);
        }
        if self.eat(b'+') {
            self.enter()?;
            let e = self.unary()?;
            self.nest -= 1;
            return Ok(e);
        }
        self.power()
    }
    fn power(&mut self) -> Result<Expr> {
        let base = self.atom()?;
        let caret = self.col();
        if self.eat(b'^') {
            self.depth += 1;
            let neg = self.eat(b'-');
            self.ws();
            let col = self.col();
            let start = self.i;
            while self.i < self.s.len() && self.s[self.i].is_ascii_digit() {
                self.i += 1;
            }
            let digits = std::str::from_utf8(&self.s[start..self.i]).unwrap_or("");
            if digits.is_empty() {
                return err(col, "expected an integer exponent after '^'");
            }
            // Digits past i64 are past the cap too.
            let k: i64 = match digits.parse::<i64>() {
                Ok(k) if k <= budget::MAX_EXPONENT => k,
                _ => {
                    return err(
                        col,
                        format!("exponent larger than {}", budget::MAX_EXPONENT),
                    )
                }
            };
            return Ok(Expr::Pow(Box::new(base), if neg { -k } else { k }, caret));
        }
        Ok(base)
    }
    fn atom(&mut self) -> Result<Expr> {
        let col = self.col();
        match self.peek() {
            None => err(col, "unexpected end of expression"),
            Some(b'(') => {
                self.i += 1;
                self.enter()?;
                let e = self.expr()?;
                self.nest -= 1;
                self.expect(b')')?;
                Ok(e)
            }
            Some(c) if c.is_ascii_digit() || c == b'.' => self.number(),
            Some(c) if c.is_ascii_alphabetic() || c == b'_' => {
                let start = self.i;
                while self.i < self.s.len()
                    && (self.s[self.i].is_ascii_alphanumeric() || self.s[self.i] == b'_')
                {
                    self.i += 1;
                }
                let name = String::from_utf8_lossy(&self.s[start..self.i]).to_string();
                match name.as_str() {
                    "sqrt" => {
                        self.expect(b'(')?;
                        self.enter()?;
                        let e = self.expr()?;
                        self.nest -= 1;
                        self.depth += 1;
                        self.expect(b')')?;
                        Ok(Expr::Sqrt(Box::new(e), col))
                    }
                    "root" => {
                        self.expect(b'(')?;
                        self.enter()?;
                        let (p, pt) = self.written(Self::expr)?;
                        let mut d = self.depth;
                        self.expect(b',')?;
                        let (lo, lot) = self.written(Self::expr)?;
                        d = d.max(self.depth);
                        self.expect(b',')?;
                        let (hi, hit) = self.written(Self::expr)?;
                        self.depth = 1 + d.max(self.depth);
                        self.nest -= 1;
                        self.expect(b')')?;
                        Ok(Expr::Root(
                            Box::new(p),
                            Box::new(lo),
                            Box::new(hi),
                            col,
                            Box::new([pt, lot, hit]),
                        ))
                    }
                    _ => {
                        self.depth = 1;
                        Ok(Expr::Var { name, col })
                    }
                }
            }
            Some(_) => err(col, format!("unexpected character {}", self.shown(self.i))),
        }
    }
    /// Parses with `f` and returns the text it consumed, as written.
    fn written(&mut self, f: fn(&mut Self) -> Result<Expr>) -> Result<(Expr, String)> {
        self.ws();
        let start = self.i;
        let e = f(self)?;
        let text: String = self.chars[start..self.i].iter().collect();
        Ok((e, text.trim().to_string()))
    }
    fn number(&mut self) -> Result<Expr> {
        let start = self.i;
        while self.i < self.s.len() && self.s[self.i].is_ascii_digit() {
            self.i += 1;
        }
        let int = std::str::from_utf8(&self.s[start..self.i])
            .unwrap_or("")
            .to_string();
        let mut frac = String::new();
        if self.i < self.s.len() && self.s[self.i] == b'.' {
            self.i += 1;
            let fs = self.i;
            while self.i < self.s.len() && self.s[self.i].is_ascii_digit() {
                self.i += 1;
            }
            frac = std::str::from_utf8(&self.s[fs..self.i])
                .unwrap_or("")
                .to_string();
        }
        if int.is_empty() && frac.is_empty() {
            return err(start + 1, "a number needs digits");
        }
        if int.len() + frac.len() > budget::MAX_LITERAL_DIGITS {
            return budget::over(
                start + 1,
                &format!("a number of {} digits", int.len() + frac.len()),
                &format!("{} digits", budget::MAX_LITERAL_DIGITS),
            );
        }
        let digits: BigInt = format!("{int}{frac}")
            .parse()
            .unwrap_or_else(|_| BigInt::zero());
        let den = num_traits::pow(BigInt::from(10), frac.len());
        self.depth = 1;
        Ok(Expr::Num(BigRational::new(digits, den)))
    }
}

/// The byte that stands for a character other than ASCII and `−` in the parser.
const OTHER: u8 = 0x80;

/// A character for a message: quoted, with its code point when it is not
/// printable ASCII (`'é' (U+00E9)`).
fn shown_char(c: char) -> String {
    if c.is_ascii_graphic() {
        format!("'{c}'")
    } else {
        format!("'{}' (U+{:04X})", c.escape_debug(), c as u32)
    }
}

/// Parses an expression string. The minus sign `−` (U+2212) is read as `-`;
/// columns count characters.
pub fn parse(text: &str) -> Result<Expr> {
    if text.len() > budget::MAX_EXPR_BYTES {
        return budget::over(
            1,
            &format!("an expression of {} bytes", text.len()),
            &format!("{} bytes", budget::MAX_EXPR_BYTES),
        );
    }
    let chars: Vec<char> = text.chars().collect();
    let bytes: Vec<u8> = chars
        .iter()
        .map(|&c| match c {
            '\u{2212}' => b'-',
            c if c.is_ascii() => c as u8,
            _ => OTHER,
        })
        .collect();
    let mut p = Parser {
        s: &bytes,
        chars: &chars,
        i: 0,
        nest: 0,
        depth: 0,
    };
    if p.peek().is_none() {
        return err(1, "empty expression");
    }
    let e = p.expr()?;
    if p.peek().is_some() {
        return err(
            p.col(),
            format!("unexpected {} after the expression", p.shown(p.i)),
        );
    }
    Ok(e)
}

/// A field that contains the tower constants, so that `sqrt` of a constant
/// can be evaluated into it.
pub trait SurdAlgebra: Field {
    /// A constant of the tower.
    fn from_surd(x: Surd) -> Self;
    /// The value as a tower constant, when it is one.
    fn as_constant(&self) -> Option<Surd>;
    /// Its size, for the budget ([`budget::Size`]).
    fn size(&self) -> Size;
    /// Its shape, for the work of an operation on it ([`entry_work`]).
    fn shape(&self) -> Shape;
}

impl SurdAlgebra for Surd {
    fn from_surd(x: Surd) -> Self {
        x
    }
    fn as_constant(&self) -> Option<Surd> {
        Some(self.clone())
    }
    fn size(&self) -> Size {
        budget::surd_size(self)
    }
    fn shape(&self) -> Shape {
        Shape::of_surd(self)
    }
}

impl SurdAlgebra for RatFunc<Surd> {
    fn from_surd(x: Surd) -> Self {
        RatFunc::constant(x)
    }
    fn as_constant(&self) -> Option<Surd> {
        (self.numer().is_constant() && self.denom().is_constant()).then(|| self.numer().coeff(0))
    }
    fn size(&self) -> Size {
        budget::ratfunc_size(self)
    }
    fn shape(&self) -> Shape {
        Shape::of_ratfunc(self)
    }
}

impl SurdAlgebra for Alpha<Surd> {
    fn from_surd(x: Surd) -> Self {
        Alpha::scalar(RatFunc::constant(x))
    }
    fn as_constant(&self) -> Option<Surd> {
        self.to_even().and_then(|f| f.as_constant())
    }
    fn size(&self) -> Size {
        self.parts()
            .iter()
            .fold(Size::default(), |s, p| s.max(budget::ratfunc_size(p)))
    }
    fn shape(&self) -> Shape {
        Shape::of_alpha(self)
    }
}

/// Where an expression is evaluated: the tower that `sqrt` extends and the
/// values of the names it may use.
#[derive(Clone, Debug)]
pub struct Env<V> {
    /// The tower of constants.
    pub tower: Tower,
    vars: Vec<(String, V)>,
    /// The meter each operation is charged to before it runs
    /// ([`WorkMeter::check_entry_ops`]), when there is one.
    pub meter: Option<WorkMeter>,
}

impl<V: SurdAlgebra> Env<V> {
    /// An environment with no names, over `tower`.
    pub fn new(tower: Tower) -> Self {
        Env {
            tower,
            vars: Vec::new(),
            meter: None,
        }
    }
    /// Charges `ops` ([`entry_work`]) to the meter, if there is one, refusing at the
    /// column of the operation past its budget.
    fn charge(&mut self, e: &Expr, ops: impl FnOnce() -> f64) -> Result<()> {
        let Some(m) = self.meter.as_mut() else {
            return Ok(());
        };
        m.check_entry_ops(ops(), || "evaluating the expression".to_string())
            .map_err(|message| AlgebraError::Parse {
                column: column_of(e),
                message,
            })
    }
    /// Evaluates both operands, then charges `ops` of their shapes.
    fn operands(
        &mut self,
        e: &Expr,
        x: &Expr,
        y: &Expr,
        ops: fn(Shape, Shape) -> f64,
    ) -> Result<(V, V)> {
        let (a, b) = (self.eval(x)?, self.eval(y)?);
        if self.meter.is_some() {
            let (sa, sb) = (a.shape(), b.shape());
            self.charge(e, || ops(sa, sb))?;
        }
        Ok((a, b))
    }
    /// Binds a name (a later binding of the same name wins).
    pub fn bind(&mut self, name: &str, value: V) {
        self.vars.push((name.to_string(), value));
    }
    /// Evaluates a parsed expression, refusing any value over the budget
    /// ([`budget`]): a power is estimated before it is computed, every other
    /// result measured.
    pub fn eval(&mut self, e: &Expr) -> Result<V> {
        let v = self.eval_step(e)?;
        if !matches!(e, Expr::Num(_) | Expr::Var { .. }) {
            v.size().check(column_of(e))?;
        }
        Ok(v)
    }
    fn eval_step(&mut self, e: &Expr) -> Result<V> {
        match e {
            Expr::Num(q) => Ok(V::from_rational(q)),
            Expr::Var { name, col } => self
                .vars
                .iter()
                .rev()
                .find(|(n, _)| n == name)
                .map(|(_, v)| v.clone())
                .ok_or_else(|| AlgebraError::Parse {
                    column: *col,
                    message: format!("unknown name '{name}'"),
                }),
            Expr::Neg(x) => Ok(-self.eval(x)?),
            Expr::Add(x, y) => {
                let (a, b) = self.operands(e, x, y, entry_work::sum_ops)?;
                Ok(a + &b)
            }
            Expr::Sub(x, y) => {
                let (a, b) = self.operands(e, x, y, entry_work::sum_ops)?;
                Ok(a - &b)
            }
            Expr::Mul(x, y) => {
                let (a, b) = self.operands(e, x, y, entry_work::product_ops)?;
                Ok(a * &b)
            }
            Expr::Div(x, y, col) => {
                let (n, d) = self.operands(e, x, y, entry_work::quotient_ops)?;
                n.div(&d).map_err(|_| AlgebraError::Parse {
                    column: *col,
                    message: "division by zero".into(),
                })
            }
            Expr::Pow(x, k, caret) => {
                let b = self.eval(x)?;
                b.size().pow(k.unsigned_abs()).check(column_of(e))?;
                if self.meter.is_some() {
                    let (sb, neg, k) = (b.shape(), *k < 0, k.unsigned_abs());
                    self.charge(e, || {
                        let inverse = if neg {
                            let big = Shape {
                                size: sb.size.pow(k),
                                ..sb
                            };
                            entry_work::quotient_ops(Shape::default(), big)
                        } else {
                            0.0
                        };
                        entry_work::power_ops(sb, k) + inverse
                    })?;
                }
                if *k >= 0 {
                    Ok(b.pow(*k as u32))
                } else {
                    b.pow((-*k) as u32).inv().map_err(|_| AlgebraError::Parse {
                        column: *caret,
                        message: "division by zero (a negative power of zero)".into(),
                    })
                }
            }
            Expr::Sqrt(x, col) => {
                let v = self.eval(x)?;
                let k = v.as_constant().ok_or_else(|| AlgebraError::Parse {
                    column: *col,
                    message: "sqrt of an expression that is not a constant".into(),
                })?;
                let at = |e: AlgebraError| AlgebraError::Parse {
                    column: *col,
                    message: e.to_string(),
                };
                // A rational radicand (√2 written again in every entry) is not charged:
                // its search divides it by each level's radicand and searches that, the
                // work of the radicands, each charged when it was adjoined.
                if let Some(m) = self.meter.as_mut().filter(|_| k.as_rational().is_none()) {
                    m.check_tower_sqrt(&k, &self.tower, || "a square root".to_string())
                        .map_err(|message| AlgebraError::Parse {
                            column: *col,
                            message,
                        })?;
                }
                if let Some(r) = self.tower.sqrt_exact(&k) {
                    return Ok(V::from_surd(r));
                }
                if self.tower.depth() >= budget::MAX_TOWER_DEPTH
                    && super::field::OrderedField::signum(&k) > 0
                {
                    return budget::over(
                        *col,
                        &format!("a square root beyond {} adjoined", self.tower.depth()),
                        &format!("{} square roots", budget::MAX_TOWER_DEPTH),
                    );
                }
                Ok(V::from_surd(self.tower.sqrt(&k).map_err(at)?))
            }
            Expr::Root(p, lo, hi, col, written) => {
                let at = |e: AlgebraError| match e {
                    AlgebraError::Parse { .. } => e,
                    e => AlgebraError::Parse {
                        column: *col,
                        message: e.to_string(),
                    },
                };
                let r = eval_root(p, lo, hi, written).map_err(at)?;
                let before = self.tower.depth();
                let v = r.to_surd(&mut self.tower).map_err(at)?;
                if self.tower.depth() > budget::MAX_TOWER_DEPTH.max(before) {
                    return budget::over(
                        *col,
                        "a root(...) that adjoins square roots",
                        &format!("{} square roots", budget::MAX_TOWER_DEPTH),
                    );
                }
                Ok(V::from_surd(v))
            }
        }
    }
    /// Parses and evaluates.
    pub fn eval_str(&mut self, text: &str) -> Result<V> {
        self.eval(&parse(text)?)
    }
}

/// The rational value of a constant expression.
fn eval_rational(e: &Expr) -> Result<BigRational> {
    let mut env: Env<Surd> = Env::new(Tower::new());
    match env.eval(e)? {
        Surd::Rat(q) => Ok(q),
        x => Err(AlgebraError::Domain {
            message: format!("{x} is not rational"),
        }),
    }
}

/// A polynomial over Q in the variable `var`, from an expression.
pub fn eval_poly_q(e: &Expr, var: &str) -> Result<Poly<Q>> {
    let mut env: Env<RatFunc<Surd>> = Env::new(Tower::new());
    env.bind(var, RatFunc::x());
    let f = env.eval(e)?;
    if !f.is_poly() {
        return Err(AlgebraError::Domain {
            message: format!("{} is not a polynomial in {var}", f.fmt_var(var)),
        });
    }
    let scale = f.denom().coeff(0).inv()?;
    let mut out = Vec::new();
    for c in f.numer().coeffs() {
        match c.clone() * &scale {
            Surd::Rat(q) => out.push(Q(q)),
            x => {
                return Err(AlgebraError::Domain {
                    message: format!("the coefficient {x} is not rational"),
                })
            }
        }
    }
    Ok(Poly::new(out))
}

/// A rational function over Q in `var`, from an expression.
pub fn eval_ratfunc_q(e: &Expr, var: &str) -> Result<RatFunc<Q>> {
    let mut env: Env<RatFunc<Surd>> = Env::new(Tower::new());
    env.bind(var, RatFunc::x());
    ratfunc_to_q(&env.eval(e)?)
}

/// A rational function with tower coefficients that are all rational, over Q.
pub fn ratfunc_to_q(f: &RatFunc<Surd>) -> Result<RatFunc<Q>> {
    let conv = |p: &Poly<Surd>| -> Result<Poly<Q>> {
        p.coeffs()
            .iter()
            .map(|c| match c {
                Surd::Rat(q) => Ok(Q(q.clone())),
                x => Err(AlgebraError::Domain {
                    message: format!("the coefficient {x} is not rational"),
                }),
            })
            .collect::<Result<Vec<_>>>()
            .map(Poly::new)
    };
    RatFunc::new(conv(f.numer())?, conv(f.denom())?)
}

/// The leftmost column recorded in an expression (1 when none is).
fn column_of(e: &Expr) -> usize {
    match e {
        Expr::Num(_) => 1,
        Expr::Var { col, .. } | Expr::Sqrt(_, col) | Expr::Root(_, _, _, col, _) => *col,
        Expr::Neg(x) | Expr::Pow(x, _, _) => column_of(x),
        Expr::Add(x, y) | Expr::Sub(x, y) | Expr::Mul(x, y) => {
            let (a, b) = (column_of(x), column_of(y));
            if a > 1 {
                a
            } else {
                b
            }
        }
        Expr::Div(x, _, col) => column_of(x).max(1).min(*col),
    }
}

/// `root(POLY, LO, HI)`; `written` holds the three arguments as the user wrote
/// them, and a message quotes them so.
fn eval_root(p: &Expr, lo: &Expr, hi: &Expr, written: &[String; 3]) -> Result<RealAlg> {
    let poly = eval_poly_q(p, "x")?;
    let (lo, hi) = (eval_rational(lo)?, eval_rational(hi)?);
    let [pt, lot, hit] = written;
    if lo > hi {
        return Err(AlgebraError::Domain {
            message: format!("root({pt}, {lot}, {hit}): needs LO ≤ HI"),
        });
    }
    if !poly.is_constant() && lo != hi {
        let (_, inside) = RealAlg::roots_inside(&poly.squarefree_part(), &lo, &hi)?;
        if inside.len() != 1 {
            return Err(AlgebraError::Domain {
                message: format!(
                    "root({pt}, {lot}, {hit}): the polynomial has {} roots between {lot} and \
                     {hit}, not exactly one",
                    inside.len()
                ),
            });
        }
    }
    RealAlg::from_interval(&poly, &lo, &hi)
}

/// A real algebraic number from `root(...)`, a rational or a square-root form.
pub fn parse_real_alg(text: &str) -> Result<RealAlg> {
    let e = parse(text)?;
    if let Expr::Root(p, lo, hi, _, written) = &e {
        return eval_root(p, lo, hi, written);
    }
    let mut t = Tower::new();
    let mut env: Env<Surd> = Env::new(t.clone());
    let v = env.eval(&e)?;
    t = env.tower;
    surd_to_real_alg(&v, &t)
}

/// An exact tower element for printing: a square-root form such as
/// `(5 - sqrt(5))/10` where the value has degree ≤ 2 over Q, else the
/// tower's own form.
pub fn surd_text(u: &Surd) -> String {
    match surd_to_real_alg(u, &Tower::new()) {
        Ok(r) => r.to_string(),
        Err(_) => u.to_string(),
    }
}

/// A tower element as a real algebraic number (any depth; depth ≤ 1 by
/// its quadratic, deeper by `nested_to_real_alg`).
pub fn surd_to_real_alg(v: &Surd, _t: &Tower) -> Result<RealAlg> {
    match v {
        Surd::Rat(q) => Ok(RealAlg::from_rational(q)),
        _ if v.depth() == 1 => {
            // v = a + b√d: (x − a)² − b²d = 0, root chosen by the sign-exact value.
            let conj = v.conjugate();
            let s = v.clone() + &conj;
            let pr = v.clone() * &conj;
            let (Some(s), Some(pr)) = (s.as_rational(), pr.as_rational()) else {
                unreachable!("a depth-1 element has rational trace and norm")
            };
            let p = Poly::new(vec![Q(pr.clone()), Q(-s.clone()), Q::one()]);
            let roots = RealAlg::roots_of(&p)?;
            let bigger = v.clone() - &conj;
            use super::field::OrderedField;
            Ok(if bigger.signum() > 0 {
                roots[roots.len() - 1].clone()
            } else {
                roots[0].clone()
            })
        }
        _ => nested_to_real_alg(v),
    }
}

/// A nonzero polynomial over Q with the root `v`: the norm of x − v down the
/// tower, one level at a time (P₀ + r·P₁ ↦ P₀² − d·P₁² for r = √d).
fn rational_annihilator(v: &Surd) -> Result<Poly<Q>> {
    let mut p: Poly<Surd> = Poly::new(vec![-v.clone(), Surd::one()]);
    loop {
        let depth = p.coeffs().iter().map(Surd::depth).max().unwrap_or(0);
        if depth == 0 {
            return Ok(p.map(|c| Q(c.as_rational().cloned().unwrap_or_default())));
        }
        let Some((_, _, d)) = p
            .coeffs()
            .iter()
            .find(|c| c.depth() == depth)
            .and_then(Surd::top_parts)
        else {
            unreachable!("a coefficient of the greatest depth has top parts")
        };
        let (mut p0, mut p1) = (Vec::new(), Vec::new());
        for c in p.coeffs() {
            match c.top_parts() {
                Some((a, b, _)) if c.depth() == depth => {
                    p0.push(a);
                    p1.push(b);
                }
                _ => {
                    p0.push(c.clone());
                    p1.push(Surd::zero());
                }
            }
        }
        let (p0, p1) = (Poly::new(p0), Poly::new(p1));
        p = p0.clone() * &p0 - &(p1.clone() * &p1).scale(&d);
    }
}

/// A tower element of any depth as a real algebraic number: the root of its
/// rational annihilator whose isolating interval holds it (exact signs).
fn nested_to_real_alg(v: &Surd) -> Result<RealAlg> {
    use super::field::OrderedField;
    use std::cmp::Ordering;
    let p = rational_annihilator(v)?;
    let sf = p.squarefree_part();
    for iv in sf.isolate_real_roots()? {
        let (lo, hi) = (Surd::Rat(iv.lo.clone()), Surd::Rat(iv.hi.clone()));
        let inside = if iv.is_exact() {
            &lo == v
        } else {
            v.cmp_exact(&lo) == Ordering::Greater && v.cmp_exact(&hi) == Ordering::Less
        };
        if inside {
            return RealAlg::from_interval(&sf, &iv.lo, &iv.hi);
        }
    }
    Err(AlgebraError::Domain {
        message: format!("{v}: no isolating interval of its annihilator holds it"),
    })
}

/// Parses a constant into `tower`.
pub fn parse_surd(text: &str, tower: &mut Tower) -> Result<Surd> {
    let mut env: Env<Surd> = Env::new(tower.clone());
    let v = env.eval_str(text)?;
    *tower = env.tower;
    Ok(v)
}

/// Parses an expression in s = sin α, c = cos α and u = sin²α into the α-field over `tower`.
pub fn parse_alpha(text: &str, tower: &mut Tower) -> Result<Alpha<Surd>> {
    parse_alpha_with(text, tower, None)
}

/// [`parse_alpha`], each operation charged before it runs to `meter` when there is one
/// ([`WorkMeter::check_entry_ops`]; a refusal is an error at the operation's column, and
/// `meter` holds what was charged up to it).
pub fn parse_alpha_with(
    text: &str,
    tower: &mut Tower,
    meter: Option<&mut WorkMeter>,
) -> Result<Alpha<Surd>> {
    let mut env: Env<Alpha<Surd>> = Env::new(tower.clone());
    env.bind("s", Alpha::s());
    env.bind("c", Alpha::c());
    env.bind("u", Alpha::u());
    env.meter = meter.as_deref().cloned();
    let v = env.eval_str(text);
    if let (Some(m), Some(charged)) = (meter, env.meter.take()) {
        *m = charged;
    }
    let v = v?;
    *tower = env.tower;
    Ok(v)
}
