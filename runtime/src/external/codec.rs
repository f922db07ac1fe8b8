//! Values on the wire, by the declared type they are for (docs/protocol.md, "Values").

use crate::ir::Program;
use crate::value::Value;
use readylog_lang::check::Ty;
use serde_json::{Value as Json, json};

/// The value `j` stands for as a value of type `ty`, or `None` when it is not one.
pub(crate) fn decode(prog: &Program, ty: &Ty, j: &Json) -> Option<Value> {
    Some(match (ty, j) {
        (Ty::Opt(_), Json::Null) => Value::None,
        (Ty::Opt(t), _) => decode(prog, t, j)?,
        (Ty::Bool, Json::Bool(b)) => Value::Bool(*b),
        (Ty::Int, Json::Number(n)) => Value::Int(n.as_i64()?),
        (Ty::Real, Json::Number(n)) => Value::Real(n.as_f64()?),
        (Ty::Text, Json::String(s)) => Value::Text(s.as_str().into()),
        (Ty::Vec2, _) => match numbers(j)?[..] {
            [x, y] => Value::Vec2(x, y),
            _ => return None,
        },
        (Ty::Vec3, _) => match numbers(j)?[..] {
            [x, y, z] => Value::Vec3(x, y, z),
            _ => return None,
        },
        (Ty::Pose, _) => match numbers(j)?[..] {
            [x, y, theta] => Value::Pose(x, y, theta),
            _ => return None,
        },
        (Ty::Domain(d, _), _) => member(prog, *d, j)?,
        (Ty::List(t), Json::Array(items)) => Value::List(
            items
                .iter()
                .map(|x| decode(prog, t, x))
                .collect::<Option<Vec<_>>>()?
                .into(),
        ),
        _ => return None,
    })
}

/// The numbers of a JSON array of numbers.
fn numbers(j: &Json) -> Option<Vec<f64>> {
    j.as_array()?.iter().map(Json::as_f64).collect()
}

/// A member of domain `d`: a symbol by its name, an integer of a range.
fn member(prog: &Program, d: usize, j: &Json) -> Option<Value> {
    let dom = prog.domains.get(d)?;
    let v = match (dom.bounds(), j) {
        (None, Json::String(s)) => Value::Sym(prog.symbols.iter().position(|x| x == s)? as u32),
        (Some(_), Json::Number(n)) => Value::Int(n.as_i64()?),
        _ => return None,
    };
    dom.contains(&v).then_some(v)
}

/// What a value of type `ty` looks like on the wire, for messages: "`Floor` (an integer
/// from 1 to 3)".
pub(crate) fn expected(prog: &Program, ty: &Ty) -> String {
    format!("`{ty}` ({})", shape(prog, ty))
}

fn shape(prog: &Program, ty: &Ty) -> String {
    match ty {
        Ty::Bool => "true or false".to_string(),
        Ty::Int => "an integer".to_string(),
        Ty::Real => "a number".to_string(),
        Ty::Text => "a string".to_string(),
        Ty::Vec2 => "an array [x, y] of numbers".to_string(),
        Ty::Vec3 => "an array [x, y, z] of numbers".to_string(),
        Ty::Pose => "an array [x, y, theta] of numbers".to_string(),
        Ty::Domain(d, _) => members(prog, *d),
        Ty::List(t) => format!("an array, each item {}", shape(prog, t)),
        Ty::Opt(t) => format!("null or {}", shape(prog, t)),
        _ => "no value the protocol can carry".to_string(),
    }
}

fn members(prog: &Program, d: usize) -> String {
    let Some(dom) = prog.domains.get(d) else {
        return "a member of an unknown domain".to_string();
    };
    let shown: Vec<String> = dom.iter().take(8).map(|m| wire(prog, &m)).collect();
    let more = if dom.len() > 8 { ", ..." } else { "" };
    match (dom.bounds(), dom.is_empty()) {
        (_, true) => "a member, but the domain has none: the handshake declares the members \
             of an `extern domain` in `domains`"
            .to_string(),
        (Some((lo, hi)), _) => format!("an integer from {lo} to {hi}"),
        (None, _) => format!("one of {}{more}", shown.join(", ")),
    }
}

/// `v` encoded for a place of type `ty` (a real is sent with a fraction even when the
/// program holds an integer there).
pub(crate) fn encode(prog: &Program, ty: &Ty, v: &Value) -> Json {
    match (ty, v) {
        (_, Value::None) => Json::Null,
        (Ty::Opt(t), _) => encode(prog, t, v),
        (Ty::Real, _) => v.as_f64().map_or(Json::Null, |x| json!(x)),
        (Ty::List(t), Value::List(items)) => {
            Json::Array(items.iter().map(|x| encode(prog, t, x)).collect())
        }
        _ => plain(prog, v),
    }
}

/// `v` encoded by its own shape.
fn plain(prog: &Program, v: &Value) -> Json {
    match v {
        Value::Bool(b) => json!(b),
        Value::Int(i) => json!(i),
        Value::Real(r) => json!(r),
        Value::Sym(s) => json!(prog.symbols.get(*s as usize)),
        Value::Text(t) => json!(t.as_ref()),
        Value::Vec2(x, y) => json!([x, y]),
        Value::Vec3(x, y, z) | Value::Pose(x, y, z) => json!([x, y, z]),
        Value::List(items) => Json::Array(items.iter().map(|x| plain(prog, x)).collect()),
        Value::None | Value::Traj(_) => Json::Null,
    }
}

/// A member shown as it is sent.
fn wire(prog: &Program, v: &Value) -> String {
    plain(prog, v).to_string()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_program;
    use readylog_lang::check::Ty;

    const PROG: &str = "domain Room = { hall, lab }\ndomain Floor = 1..3\n\
        domain Dir = { north }\nproc main() { nil; }";

    fn room(p: &Program) -> Ty {
        Ty::Domain(
            p.domains.iter().position(|d| d.name == "Room").unwrap(),
            "Room".into(),
        )
    }

    fn floor(p: &Program) -> Ty {
        Ty::Domain(
            p.domains.iter().position(|d| d.name == "Floor").unwrap(),
            "Floor".into(),
        )
    }

    fn dec(p: &Program, ty: &Ty, text: &str) -> Option<Value> {
        decode(p, ty, &serde_json::from_str(text).unwrap())
    }

    fn sym(p: &Program, name: &str) -> Value {
        Value::Sym(p.symbols.iter().position(|s| s == name).unwrap() as u32)
    }

    #[test]
    fn every_type_decodes_its_encoding() {
        let p = test_program(PROG);
        let list = |t: Ty| Ty::List(Box::new(t));
        let opt = |t: Ty| Ty::Opt(Box::new(t));
        let cases = [
            (Ty::Bool, "true", Value::Bool(true)),
            (Ty::Int, "-7", Value::Int(-7)),
            (Ty::Real, "2", Value::Real(2.0)),
            (Ty::Real, "2.5", Value::Real(2.5)),
            (Ty::Text, "\"lab\"", Value::Text("lab".into())),
            (Ty::Vec2, "[1, 2.5]", Value::Vec2(1.0, 2.5)),
            (Ty::Vec3, "[1, 2, 3]", Value::Vec3(1.0, 2.0, 3.0)),
            (Ty::Pose, "[1, 2, 0.5]", Value::Pose(1.0, 2.0, 0.5)),
            (room(&p), "\"lab\"", sym(&p, "lab")),
            (floor(&p), "3", Value::Int(3)),
            (
                list(Ty::Int),
                "[1, 2, 3]",
                Value::List(vec![Value::Int(1), Value::Int(2), Value::Int(3)].into()),
            ),
            (list(Ty::Int), "[]", Value::List(Vec::new().into())),
            (opt(room(&p)), "null", Value::None),
            (opt(room(&p)), "\"hall\"", sym(&p, "hall")),
            (
                list(opt(Ty::Int)),
                "[null, 4]",
                Value::List(vec![Value::None, Value::Int(4)].into()),
            ),
        ];
        for (ty, text, want) in cases {
            assert_eq!(dec(&p, &ty, text), Some(want.clone()), "{ty} from {text}");
            let back = encode(&p, &ty, &want);
            assert_eq!(
                dec(&p, &ty, &back.to_string()),
                Some(want),
                "{ty} round trip"
            );
        }
    }

    #[test]
    fn a_value_of_another_type_is_refused() {
        let p = test_program(PROG);
        let cases = [
            (Ty::Bool, "1"),
            (Ty::Int, "2.0"),
            (Ty::Int, "\"3\""),
            (Ty::Int, "18446744073709551615"),
            (Ty::Real, "\"soon\""),
            (Ty::Text, "3"),
            (Ty::Vec2, "[1, 2, 3]"),
            (Ty::Vec3, "[1, 2]"),
            (Ty::Pose, "[1, \"a\", 3]"),
            (room(&p), "42"),
            (room(&p), "\"north\""),
            (room(&p), "\"kitchen\""),
            (floor(&p), "4"),
            (floor(&p), "\"hall\""),
            (Ty::List(Box::new(Ty::Int)), "[1, 2, 3.5]"),
            (Ty::List(Box::new(Ty::Int)), "{}"),
            (room(&p), "null"),
        ];
        for (ty, text) in cases {
            assert_eq!(dec(&p, &ty, text), None, "{ty} from {text}");
        }
    }

    #[test]
    fn reals_are_sent_with_a_fraction_and_symbols_as_strings() {
        let p = test_program(PROG);
        assert_eq!(encode(&p, &Ty::Real, &Value::Int(4)).to_string(), "4.0");
        assert_eq!(
            encode(&p, &room(&p), &sym(&p, "lab")).to_string(),
            "\"lab\""
        );
        assert_eq!(
            encode(&p, &Ty::Opt(Box::new(Ty::Int)), &Value::None),
            Json::Null
        );
    }

    #[test]
    fn the_expected_shape_names_the_type_and_its_members() {
        let p = test_program(PROG);
        assert_eq!(expected(&p, &room(&p)), "`Room` (one of \"hall\", \"lab\")");
        assert_eq!(expected(&p, &floor(&p)), "`Floor` (an integer from 1 to 3)");
        assert_eq!(
            expected(&p, &Ty::List(Box::new(Ty::Opt(Box::new(Ty::Int))))),
            "`list<int?>` (an array, each item null or an integer)"
        );
    }
}
