//! The expression syntax of the CLI contract, parsed straight into values:
//! integers, `+ - * / ^`, parentheses, `sqrt(...)`, and the variables `u`
//! (or `R`), `s`, `c`. Grammar: sum := product (('+'|'-') product)*;
//! product := unary (('*'|'/') unary)*; unary := '-' unary | power;
//! power := atom ('^' integer)?; atom := integer | name | sqrt(sum) | (sum).
//! `root(...)` is not accepted: no committed certificate uses it.

use crate::poly::QPoly;
use crate::ring::{Alpha, Frac};
use crate::tower::{sqrt, Num};
use num_bigint::BigInt;
use num_rational::BigRational as Q;

struct P<'a> {
    s: &'a [u8],
    i: usize,
}

impl P<'_> {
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
    fn sum(&mut self) -> Result<Frac, String> {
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
    fn product(&mut self) -> Result<Frac, String> {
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
    fn unary(&mut self) -> Result<Frac, String> {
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
            let mut r = Frac::of(Alpha::int(1));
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
    fn atom(&mut self) -> Result<Frac, String> {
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
                Ok(Frac::of(Alpha::num(Num::rat(Q::from_integer(n)))))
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
                    let x = v
                        .whole()
                        .and_then(|a| a.as_num())
                        .ok_or("sqrt of a non-constant")?;
                    return Ok(Frac::of(Alpha::num(sqrt(&x)?)));
                }
                Alpha::var(&name)
                    .map(Frac::of)
                    .ok_or_else(|| format!("unknown name '{name}'"))
            }
            _ => Err(format!("unexpected text at column {}", self.i + 1)),
        }
    }
}

/// Parses an expression into a quotient of α-ring elements.
pub fn frac(text: &str) -> Result<Frac, String> {
    let mut p = P {
        s: text.as_bytes(),
        i: 0,
    };
    let v = p.sum().map_err(|e| format!("'{text}': {e}"))?;
    if p.peek().is_some() {
        return Err(format!("'{text}': unexpected text at column {}", p.i + 1));
    }
    Ok(v)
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
