//! A program's text to its [`Program`]: assemblies of statements, each
//! checked for its arguments.

use super::{error, Assembly, Face, Program, ProgramError, Statement};
use glam::DVec3;

fn parse_axis(s: &str) -> Option<usize> {
    match s {
        "X" => Some(0),
        "Y" => Some(1),
        "Z" => Some(2),
        _ => None,
    }
}

impl Program {
    /// Parses a program's text.
    pub fn parse(text: &str) -> Result<Program, ProgramError> {
        let mut assemblies: Vec<Assembly> = Vec::new();
        let mut current: Option<Assembly> = None;
        for (n, raw) in text.lines().enumerate() {
            let line = raw.trim();
            let ctx = || format!("line {}: {line:?}", n + 1);
            if line.is_empty() {
                continue;
            }
            if let Some(rest) = line.strip_prefix("Assembly ") {
                if current.is_some() {
                    return Err(error(ctx(), "an Assembly inside another (missing `}`)"));
                }
                let name = rest.trim_end_matches('{').trim();
                if name.is_empty() {
                    return Err(error(ctx(), "an Assembly without a name"));
                }
                current = Some(Assembly { name: name.to_string(), statements: Vec::new() });
                continue;
            }
            if line == "}" {
                let a = current.take().ok_or_else(|| error(ctx(), "`}` outside an Assembly"))?;
                if !matches!(a.statements.first(), Some(Statement::Cuboid { name, .. }) if name == "bbox") {
                    return Err(error(ctx(), format!("assembly {} does not begin with its bbox", a.name)));
                }
                assemblies.push(a);
                continue;
            }
            let a = current.as_mut().ok_or_else(|| error(ctx(), "a statement outside an Assembly"))?;
            a.statements.push(parse_statement(line).map_err(|m| error(ctx(), m))?);
        }
        if current.is_some() {
            return Err(error("end of text", "the last Assembly is not closed"));
        }
        if assemblies.is_empty() {
            return Err(error("whole text", "no Assembly"));
        }
        let names: Vec<&str> = assemblies.iter().map(|a| a.name.as_str()).collect();
        for a in &assemblies {
            for s in &a.statements {
                if let Statement::Cuboid { name, .. } = s {
                    if name.starts_with("Program_") && !names.contains(&name.as_str()) {
                        return Err(error(
                            format!("assembly {}", a.name),
                            format!("{name} is declared but has no Assembly"),
                        ));
                    }
                }
            }
        }
        Ok(Program { assemblies })
    }
}

fn parse_statement(line: &str) -> Result<Statement, String> {
    let open = line.find('(').ok_or("no `(`")?;
    let close = line.rfind(')').ok_or("no `)`")?;
    if close < open {
        return Err("`)` before `(`".into());
    }
    let args: Vec<&str> = line[open + 1..close].split(',').map(str::trim).collect();
    let head = line[..open].trim();
    let num = |i: usize| -> Result<f64, String> {
        let s = args.get(i).ok_or_else(|| format!("argument {} is missing", i + 1))?;
        let v: f64 = s.parse().map_err(|_| format!("argument {} ({s:?}) is not a number", i + 1))?;
        if v.is_finite() {
            Ok(v)
        } else {
            Err(format!("argument {} is not finite", i + 1))
        }
    };
    let name = |i: usize| -> Result<String, String> {
        let s = args.get(i).ok_or_else(|| format!("argument {} is missing", i + 1))?;
        if s.is_empty() || !s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
            return Err(format!("argument {} ({s:?}) is not a cuboid name", i + 1));
        }
        Ok(s.to_string())
    };
    let count = |n: usize| -> Result<(), String> {
        if args.len() == n {
            Ok(())
        } else {
            Err(format!("{} arguments, expected {n}", args.len()))
        }
    };
    let axis = |i: usize| -> Result<usize, String> {
        let s = args.get(i).ok_or_else(|| format!("argument {} is missing", i + 1))?;
        parse_axis(s).ok_or_else(|| format!("axis {s:?}: expected X, Y or Z"))
    };
    if let Some((lhs, rhs)) = head.split_once('=') {
        if rhs.trim() != "Cuboid" {
            return Err(format!("unknown constructor {:?}", rhs.trim()));
        }
        let name = lhs.trim().to_string();
        if name.is_empty() {
            return Err("a Cuboid without a name".into());
        }
        if args.len() != 3 && args.len() != 4 {
            return Err(format!("{} arguments, expected 3 or 4", args.len()));
        }
        let dims = DVec3::new(num(0)?, num(1)?, num(2)?);
        if dims.min_element() <= 0.0 {
            return Err(format!("dimensions {dims} must be positive"));
        }
        let aligned = match args.get(3) {
            None | Some(&"False") => false,
            Some(&"True") => true,
            Some(s) => return Err(format!("aligned flag {s:?}: expected True or False")),
        };
        return Ok(Statement::Cuboid { name, dims, aligned });
    }
    match head {
        "attach" => {
            count(8)?;
            Ok(Statement::Attach {
                moved: name(0)?,
                to: name(1)?,
                at: DVec3::new(num(2)?, num(3)?, num(4)?),
                on: DVec3::new(num(5)?, num(6)?, num(7)?),
            })
        }
        "squeeze" => {
            count(6)?;
            let face = Face::parse(args[3]).ok_or_else(|| format!("face {:?}", args[3]))?;
            Ok(Statement::Squeeze { moved: name(0)?, first: name(1)?, second: name(2)?, face, u: num(4)?, v: num(5)? })
        }
        "reflect" => {
            count(2)?;
            Ok(Statement::Reflect { part: name(0)?, axis: axis(1)? })
        }
        "translate" => {
            count(4)?;
            let copies: usize = args[2].parse().map_err(|_| format!("copies {:?} is not a count", args[2]))?;
            if copies == 0 || copies > 64 {
                return Err(format!("{copies} copies (1 to 64 allowed)"));
            }
            Ok(Statement::Translate { part: name(0)?, axis: axis(1)?, copies, distance: num(3)? })
        }
        other => Err(format!("unknown statement {other:?}")),
    }
}
