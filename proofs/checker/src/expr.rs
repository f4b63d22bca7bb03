//! The expression syntax of the CLI contract, parsed straight into values:
//! integers, `+ - * / ^`, parentheses, `sqrt(...)`, and the variables `u`
//! (or `R`), `s`, `c`. Grammar: sum := product (('+'|'-') product)*;
//! product := unary (('*'|'/') unary)*; unary := '-' unary | power;
//! power := atom ('^' integer)?; atom := integer | name | sqrt(sum) | (sum).
//! `root(...)` is not accepted: no committed certificate uses it.
//!
//! The parser evaluates into any [`Val`]: [`Frac`] (quotients of the α-ring)
//! for every certificate, and the linear forms of `beta.rs` for the 5S axes
//! with β as a parameter. Names other than u, R, s, c are looked up in the
//! constants a root binds ([`frac_with`]).

use crate::poly::QPoly;
use crate::ring::{Alpha, Frac};
use crate::tower::{sqrt, Num};
use num_bigint::BigInt;
use num_rational::BigRational as Q;

/// A value the parser computes with: a ring with a partial division and a
/// square root of constants.
pub trait Val: Sized + Clone {
    /// An integer.
    fn int(n: BigInt) -> Self;
    /// Sum.
    fn add(&self, o: &Self) -> Result<Self, String>;
    /// Negation.
    fn neg(&self) -> Self;
    /// Product.
    fn mul(&self, o: &Self) -> Result<Self, String>;
    /// Quotient.
    fn div(&self, o: &Self) -> Result<Self, String>;
    /// √x of a constant x ≥ 0.
    fn sqrt(&self) -> Result<Self, String>;
}

impl Val for Frac {
    fn int(n: BigInt) -> Frac {
        Frac::of(Alpha::num(Num::rat(Q::from_integer(n))))
    }
    fn add(&self, o: &Frac) -> Result<Frac, String> {
        Frac::add(self, o)
    }
    fn neg(&self) -> Frac {
        Frac::neg(self)
    }
    fn mul(&self, o: &Frac) -> Result<Frac, String> {
        Frac::mul(self, o)
    }
    fn div(&self, o: &Frac) -> Result<Frac, String> {
        Frac::div(self, o)
    }
    fn sqrt(&self) -> Result<Frac, String> {
        let x = self
            .whole()
            .and_then(|a| a.as_num())
            .ok_or("sqrt of a non-constant")?;
        Ok(Frac::of(Alpha::num(sqrt(&x)?)))
    }
}

/// The value of a name, when it has one.
pub type Names<'n, V> = &'n dyn Fn(&str) -> Option<V>;

struct P<'a, 'n, V> {
    s: &'a [u8],
    i: usize,
    names: Names<'n, V>,
}

impl<V: Val> P<'_, '_, V> {
    fn ws(&mut self) {
        while self.i < self.s.len() && self.s[self.i] == b' ' {
            self.i += 1;
        }
    }
    fn peek(&mut self) -> Option<u8> {
        self.ws();
        self.s.get(self.i).copied()
    }
    fn eat(&mut self, c: u8) -> bool {
        if self.peek() == Some(c) {
            self.i += 1;
            true
        } else {
            false
        }
    }
    fn sum(&mut self) -> Result<V, String> {
        let mut a = self.product()?;
        loop {
            if self.eat(b'+') {
                a = a.add(&self.product()?)?;
            } else if self.eat(b'-') {
                a = a.add(&self.product()?.neg())?;
            } else {
                return Ok(a);
            }
        }
    }
    fn product(&mut self) -> Result<V, String> {
        let mut a = self.unary()?;
        loop {
            if self.eat(b'*') {
                a = a.mul(&self.unary()?)?;
            } else if self.eat(b'/') {
                a = a.div(&self.unary()?)?;
            } else {
                return Ok(a);
            }
        }
    }
    fn unary(&mut self) -> Result<V, String> {
        if self.eat(b'-') {
            return Ok(self.unary()?.neg());
        }
        let base = self.atom()?;
        if self.eat(b'^') {
            let k = self.digits()?;
            let k: u32 = k.parse().map_err(|_| "exponent too large")?;
            if k > 64 {
                return Err("exponent too large".into());
            }
            let mut r = V::int(1.into());
            for _ in 0..k {
                r = r.mul(&base)?;
            }
            return Ok(r);
        }
        Ok(base)
    }
    fn digits(&mut self) -> Result<String, String> {
        self.ws();
        let st = self.i;
        while self.i < self.s.len() && self.s[self.i].is_ascii_digit() {
            self.i += 1;
        }
        if st == self.i {
            return Err(format!("a number expected at column {}", st + 1));
        }
        Ok(String::from_utf8_lossy(&self.s[st..self.i]).into_owned())
    }
    fn atom(&mut self) -> Result<V, String> {
        match self.peek() {
            Some(b'(') => {
                self.i += 1;
                let v = self.sum()?;
                if !self.eat(b')') {
                    return Err(format!("')' expected at column {}", self.i + 1));
                }
                Ok(v)
            }
            Some(c) if c.is_ascii_digit() => {
                let d = self.digits()?;
                let n: BigInt = d.parse().map_err(|_| "bad integer")?;
                Ok(V::int(n))
            }
            Some(c) if c.is_ascii_alphabetic() => {
                let st = self.i;
                while self.i < self.s.len() && self.s[self.i].is_ascii_alphabetic() {
                    self.i += 1;
                }
                let name = String::from_utf8_lossy(&self.s[st..self.i]).into_owned();
                if name == "sqrt" {
                    if !self.eat(b'(') {
                        return Err("'(' expected after sqrt".into());
                    }
                    let v = self.sum()?;
                    if !self.eat(b')') {
                        return Err("')' expected after sqrt(".into());
                    }
                    return v.sqrt();
                }
                (self.names)(&name).ok_or_else(|| format!("unknown name '{name}'"))
            }
            _ => Err(format!("unexpected text at column {}", self.i + 1)),
        }
    }
}

/// Parses an expression into a value of `V`, names looked up in `names`.
pub fn eval<V: Val>(text: &str, names: Names<V>) -> Result<V, String> {
    let mut p = P {
        s: text.as_bytes(),
        i: 0,
        names,
    };
    let v = p.sum().map_err(|e| format!("'{text}': {e}"))?;
    if p.peek().is_some() {
        return Err(format!("'{text}': unexpected text at column {}", p.i + 1));
    }
    Ok(v)
}

/// Parses an expression into a quotient of α-ring elements (names u, R, s, c).
pub fn frac(text: &str) -> Result<Frac, String> {
    eval(text, &|n| Alpha::var(n).map(Frac::of))
}

/// Like [`frac`], with the constants `consts` bound besides u, R, s, c.
pub fn frac_with(text: &str, consts: &[(String, Frac)]) -> Result<Frac, String> {
    eval(text, &|n| match consts.iter().find(|(k, _)| k == n) {
        Some((_, v)) => Some(v.clone()),
        None => Alpha::var(n).map(Frac::of),
    })
}

/// An element of the α-ring (no division by a non-constant).
pub fn alpha(text: &str) -> Result<Alpha, String> {
    frac(text)?
        .whole()
        .ok_or_else(|| format!("'{text}' is not a polynomial in s, c"))
}

/// A number of the tower.
pub fn num(text: &str) -> Result<Num, String> {
    alpha(text)?
        .as_num()
        .ok_or_else(|| format!("'{text}' is not a constant"))
}

/// A rational.
pub fn rat(text: &str) -> Result<Q, String> {
    num(text)?
        .as_rat()
        .ok_or_else(|| format!("'{text}' is not rational"))
}

/// A polynomial in u (or R) over Q.
pub fn qpoly(text: &str) -> Result<QPoly, String> {
    alpha(text)?
        .as_qpoly()
        .ok_or_else(|| format!("'{text}' is not a polynomial over Q"))
}
