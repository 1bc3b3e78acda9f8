//! Reading the design's JSON shape, `{"ontologies": [{"dynamic", "static", "task"}]}`,
//! with a precise message for every way it can be wrong.

use serde_json::{Map, Value};

use crate::{check_name, Problem, Relation};

const TOP_KEYS: &[&str] = &["ontologies"];
const RELATION_KEYS: &[&str] = &["dynamic", "static", "task"];

/// Parses `text` into relations, collecting every problem found (a syntax error stops
/// the parse, so it is then the only problem).
pub(crate) fn parse_all(text: &str) -> (Vec<Relation>, Vec<Problem>) {
    let value: Value = match serde_json::from_str(text) {
        Ok(v) => v,
        Err(e) => {
            let problem = Problem::Syntax {
                message: syntax_message(&e),
                line: e.line(),
                column: e.column(),
            };
            return (Vec::new(), vec![problem]);
        }
    };
    parse_value(&value)
}

/// Like [`parse_all`] for an already-parsed JSON value.
pub(crate) fn parse_value(value: &Value) -> (Vec<Relation>, Vec<Problem>) {
    let mut problems = Vec::new();
    let mut relations = Vec::new();
    let Some(top) = expect_object(value, "document", &mut problems) else {
        return (relations, problems);
    };
    unknown_keys(top, TOP_KEYS, "document", &mut problems);
    let Some(list) = top.get("ontologies") else {
        problems.push(Problem::MissingKey {
            at: "document".into(),
            key: "ontologies",
        });
        return (relations, problems);
    };
    let Value::Array(items) = list else {
        problems.push(Problem::WrongType {
            at: "ontologies".into(),
            expected: "an array",
            got: type_name(list),
        });
        return (relations, problems);
    };
    // Index in the file of each kept relation, for duplicate messages.
    let mut indices = Vec::new();
    for (i, item) in items.iter().enumerate() {
        let at = format!("ontologies[{i}]");
        let Some(obj) = expect_object(item, &at, &mut problems) else {
            continue;
        };
        unknown_keys(obj, RELATION_KEYS, &at, &mut problems);
        let mut names = Vec::with_capacity(3);
        for key in RELATION_KEYS {
            let field_at = format!("{at}.{key}");
            match obj.get(*key) {
                None => problems.push(Problem::MissingKey {
                    at: at.clone(),
                    key,
                }),
                Some(Value::String(s)) => match check_name(&field_at, s) {
                    Ok(name) => names.push(name),
                    Err(p) => problems.push(p),
                },
                Some(other) => problems.push(Problem::WrongType {
                    at: field_at,
                    expected: "a string",
                    got: type_name(other),
                }),
            }
        }
        let [dynamic, static_object, task] = match <[String; 3]>::try_from(names) {
            Ok(n) => n,
            Err(_) => continue,
        };
        if let Some(k) = relations
            .iter()
            .position(|r: &Relation| r.dynamic == dynamic)
        {
            problems.push(Problem::Duplicate {
                dynamic,
                first: indices[k],
                second: i,
            });
            continue;
        }
        relations.push(Relation {
            dynamic,
            static_object,
            task,
        });
        indices.push(i);
    }
    (relations, problems)
}

fn expect_object<'a>(
    value: &'a Value,
    at: &str,
    problems: &mut Vec<Problem>,
) -> Option<&'a Map<String, Value>> {
    match value {
        Value::Object(map) => Some(map),
        other => {
            problems.push(Problem::WrongType {
                at: at.into(),
                expected: "an object",
                got: type_name(other),
            });
            None
        }
    }
}

fn unknown_keys(obj: &Map<String, Value>, allowed: &[&str], at: &str, problems: &mut Vec<Problem>) {
    for key in obj.keys() {
        if !allowed.contains(&key.as_str()) {
            problems.push(Problem::UnknownKey {
                at: at.into(),
                key: key.clone(),
                expected: allowed
                    .iter()
                    .map(|k| format!("{k:?}"))
                    .collect::<Vec<_>>()
                    .join(", "),
            });
        }
    }
}

fn type_name(value: &Value) -> &'static str {
    match value {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

/// serde_json's message without its trailing " at line L column C" (we add our own).
fn syntax_message(e: &serde_json::Error) -> String {
    let full = e.to_string();
    match full.rfind(" at line ") {
        Some(i) => full[..i].to_string(),
        None => full,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn problems(text: &str) -> Vec<String> {
        parse_all(text).1.iter().map(|p| p.to_string()).collect()
    }

    #[test]
    fn reports_each_problem_with_its_place() {
        assert_eq!(
            problems(r#"{"ontologies": [{"dynamic": "cup", "static": "table", "tsk": "x"}]}"#),
            [
                r#"ontologies[0]: unknown key "tsk" (expected "dynamic", "static", "task")"#,
                r#"ontologies[0]: missing key "task""#,
            ]
        );
        assert_eq!(
            problems(r#"{"ontologies": [{"dynamic": "", "static": 3, "task": "x"}]}"#),
            [
                "ontologies[0].dynamic: empty name",
                "ontologies[0].static: expected a string, got a number",
            ]
        );
        assert_eq!(
            problems(r#"{"relations": []}"#),
            [
                r#"document: unknown key "relations" (expected "ontologies")"#,
                r#"document: missing key "ontologies""#,
            ]
        );
        assert_eq!(
            problems("[1]"),
            ["document: expected an object, got an array"]
        );
    }

    /// A file is held to the rules of [`Relation::new`]: names trimmed, too long or
    /// multi-line names refused with their place.
    #[test]
    fn file_names_are_checked_as_relation_new_checks_them() {
        let long = "x".repeat(crate::MAX_NAME_CHARS + 1);
        let text = format!(
            r#"{{"ontologies": [{{"dynamic": " cup ", "static": "table", "task": "a\nb"}},
                {{"dynamic": "{long}", "static": "shelf", "task": "storing"}}]}}"#
        );
        let got = problems(&text);
        assert_eq!(got.len(), 2, "{got:?}");
        assert!(got[0].starts_with("ontologies[0].task: "), "{got:?}");
        assert!(got[1].starts_with("ontologies[1].dynamic: "), "{got:?}");
        let (relations, _) = parse_all(
            r#"{"ontologies": [{"dynamic": " cup ", "static": "table", "task": "drinking"}]}"#,
        );
        assert_eq!(
            relations,
            [Relation::new("cup", "table", "drinking").unwrap()]
        );
    }

    #[test]
    fn duplicate_dynamic_names_both_indices() {
        let text = r#"{"ontologies": [
            {"dynamic": "cup", "static": "table", "task": "drinking"},
            {"dynamic": "mouse", "static": "table", "task": "pointing"},
            {"dynamic": "cup", "static": "shelf", "task": "storing"}]}"#;
        let (relations, problems) = parse_all(text);
        assert_eq!(relations.len(), 2);
        assert_eq!(
            problems[0],
            Problem::Duplicate {
                dynamic: "cup".into(),
                first: 0,
                second: 2
            }
        );
    }

    #[test]
    fn syntax_error_has_line_and_column() {
        let p = parse_all("{\n  \"ontologies\": [\n}").1;
        match &p[..] {
            [Problem::Syntax { line, .. }] => assert_eq!(*line, 3),
            other => panic!("expected one syntax problem, got {other:?}"),
        }
    }
}
