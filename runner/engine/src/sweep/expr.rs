//! Arithmetic expressions for `[derived]` values: numbers, parameter names, + − * / % ^,
//! parentheses, and the functions sqrt exp ln log10 sin cos tan atan abs floor ceil round min max,
//! plus the constant `pi`. `^` is right-associative and binds tighter than unary minus
//! (`-2^2 = -4`). Nesting (parentheses, unary signs, function calls, `^` chains) is limited to
//! [`MAX_DEPTH`] levels, so a hostile expression is an error instead of a stack overflow.

use std::collections::HashMap;

/// Deepest nesting of an expression: far beyond anything written by hand, far below what the
/// recursive-descent parser's stack can hold.
pub const MAX_DEPTH: usize = 200;

/// Evaluates `src` with the given variables; errors name the offending token.
pub fn evaluate(src: &str, vars: &HashMap<String, f64>) -> Result<f64, String> {
    let tokens = tokenize(src)?;
    let mut p = Parser { tokens, pos: 0, vars, depth: 0 };
    let v = p.expr()?;
    if p.pos != p.tokens.len() {
        return Err(format!("unexpected `{}` in expression `{src}`", p.tokens[p.pos]));
    }
    Ok(v)
}

#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Num(f64),
    Ident(String),
    Op(char),
}

impl std::fmt::Display for Tok {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Tok::Num(x) => write!(f, "{x}"),
            Tok::Ident(s) => f.write_str(s),
            Tok::Op(c) => write!(f, "{c}"),
        }
    }
}

fn tokenize(src: &str) -> Result<Vec<Tok>, String> {
    let chars: Vec<char> = src.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if c.is_whitespace() {
            i += 1;
        } else if c.is_ascii_digit() || c == '.' {
            let start = i;
            while i < chars.len()
                && (chars[i].is_ascii_alphanumeric()
                    || chars[i] == '.'
                    || chars[i] == '_'
                    || ((chars[i] == '+' || chars[i] == '-') && matches!(chars[i - 1], 'e' | 'E')))
            {
                i += 1;
            }
            let text: String = chars[start..i].iter().filter(|&&c| c != '_').collect();
            out.push(Tok::Num(text.parse().map_err(|_| format!("bad number `{text}`"))?));
        } else if c.is_alphabetic() || c == '_' {
            let start = i;
            while i < chars.len() && (chars[i].is_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            out.push(Tok::Ident(chars[start..i].iter().collect()));
        } else if "+-*/%^(),".contains(c) {
            out.push(Tok::Op(c));
            i += 1;
        } else {
            return Err(format!("unexpected character `{c}` in expression `{src}`"));
        }
    }
    Ok(out)
}

struct Parser<'a> {
    tokens: Vec<Tok>,
    pos: usize,
    vars: &'a HashMap<String, f64>,
    depth: usize,
}

impl Parser<'_> {
    fn peek_op(&self) -> Option<char> {
        match self.tokens.get(self.pos) {
            Some(Tok::Op(c)) => Some(*c),
            _ => None,
        }
    }
    fn expect(&mut self, c: char) -> Result<(), String> {
        if self.peek_op() == Some(c) {
            self.pos += 1;
            Ok(())
        } else {
            Err(format!("expected `{c}`"))
        }
    }
    fn expr(&mut self) -> Result<f64, String> {
        let mut v = self.term()?;
        while let Some(c @ ('+' | '-')) = self.peek_op() {
            self.pos += 1;
            let r = self.term()?;
            v = if c == '+' { v + r } else { v - r };
        }
        Ok(v)
    }
    fn term(&mut self) -> Result<f64, String> {
        let mut v = self.unary()?;
        while let Some(c @ ('*' | '/' | '%')) = self.peek_op() {
            self.pos += 1;
            let r = self.unary()?;
            v = match c {
                '*' => v * r,
                '/' => v / r,
                _ => v.rem_euclid(r),
            };
        }
        Ok(v)
    }
    fn unary(&mut self) -> Result<f64, String> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(format!("expression nested more than {MAX_DEPTH} levels deep"));
        }
        let v = self.unary_inner();
        self.depth -= 1;
        v
    }
    fn unary_inner(&mut self) -> Result<f64, String> {
        if self.peek_op() == Some('-') {
            self.pos += 1;
            return Ok(-self.unary()?);
        }
        if self.peek_op() == Some('+') {
            self.pos += 1;
            return self.unary();
        }
        self.power()
    }
    fn power(&mut self) -> Result<f64, String> {
        let base = self.primary()?;
        if self.peek_op() == Some('^') {
            self.pos += 1;
            let exp = self.unary()?;
            return Ok(base.powf(exp));
        }
        Ok(base)
    }
    fn primary(&mut self) -> Result<f64, String> {
        let tok = self.tokens.get(self.pos).cloned().ok_or("unexpected end of expression")?;
        self.pos += 1;
        match tok {
            Tok::Num(x) => Ok(x),
            Tok::Op('(') => {
                let v = self.expr()?;
                self.expect(')')?;
                Ok(v)
            }
            Tok::Ident(name) if self.peek_op() == Some('(') => {
                self.pos += 1;
                let mut args = vec![self.expr()?];
                while self.peek_op() == Some(',') {
                    self.pos += 1;
                    args.push(self.expr()?);
                }
                self.expect(')')?;
                call(&name, &args)
            }
            Tok::Ident(name) if name == "pi" => Ok(std::f64::consts::PI),
            Tok::Ident(name) => {
                self.vars.get(&name).copied().ok_or_else(|| format!("unknown name `{name}` (not a numeric parameter)"))
            }
            Tok::Op(c) => Err(format!("unexpected `{c}`")),
        }
    }
}

fn call(name: &str, args: &[f64]) -> Result<f64, String> {
    let one = |f: fn(f64) -> f64| {
        if args.len() == 1 {
            Ok(f(args[0]))
        } else {
            Err(format!("`{name}` takes one argument, got {}", args.len()))
        }
    };
    match name {
        "sqrt" => one(f64::sqrt),
        "exp" => one(f64::exp),
        "ln" => one(f64::ln),
        "log10" => one(f64::log10),
        "sin" => one(f64::sin),
        "cos" => one(f64::cos),
        "tan" => one(f64::tan),
        "atan" => one(f64::atan),
        "abs" => one(f64::abs),
        "floor" => one(f64::floor),
        "ceil" => one(f64::ceil),
        "round" => one(f64::round),
        "min" | "max" if !args.is_empty() => {
            let f = if name == "min" { f64::min } else { f64::max };
            Ok(args.iter().copied().fold(args[0], f))
        }
        _ => Err(format!("unknown function `{name}`")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn precedence_and_functions() {
        let vars: HashMap<String, f64> = [("n".to_string(), 4.0), ("x0".to_string(), 2.0)].into();
        let e = |s: &str| evaluate(s, &vars).unwrap();
        assert_eq!(e("2*n+1"), 9.0);
        assert_eq!(e("x0 / n"), 0.5);
        assert_eq!(e("-2^2"), -4.0);
        assert_eq!(e("2^3^2"), 512.0);
        assert_eq!(e("max(n, 7, 3) % 4"), 3.0);
        assert_eq!(e("sqrt(n) * (1 + 1e-1)"), 2.2);
        assert!((e("cos(pi)") + 1.0).abs() < 1e-15);
        assert!(evaluate("n +", &vars).is_err());
        assert!(evaluate("m * 2", &vars).unwrap_err().contains("`m`"));
        assert!(evaluate("foo(1)", &vars).unwrap_err().contains("unknown function"));
    }

    #[test]
    fn nesting_is_bounded() {
        let vars = HashMap::new();
        let deep = |open: &str, close: &str, n: usize| format!("{}1{}", open.repeat(n), close.repeat(n));
        assert_eq!(evaluate(&deep("(", ")", 150), &vars), Ok(1.0));
        assert_eq!(evaluate(&deep("-", "", 150), &vars), Ok(1.0));
        for e in [deep("(", ")", 50_000), deep("-", "", 50_000), deep("abs(", ")", 50_000), "2^".repeat(50_000) + "1"] {
            assert!(evaluate(&e, &vars).unwrap_err().contains("nested more than"), "{}", &e[..20]);
        }
    }
}
