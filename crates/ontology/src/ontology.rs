use serde::{Deserialize, Serialize};

use crate::parse::{parse_all, parse_value};
use crate::{check_name, Problem, Relation, SetOutcome};

/// The ontology: an ordered list of relations, at most one per dynamic object.
///
/// Serialises to and from the design's shape,
/// `{"ontologies": [{"dynamic": "screwdriver", "static": "table", "task": "screwing"}]}`;
/// deserialising validates (unknown keys, empty names, duplicate dynamic objects).
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(try_from = "serde_json::Value")]
pub struct Ontology {
    ontologies: Vec<Relation>,
}

impl Ontology {
    /// An empty ontology.
    pub fn new() -> Self {
        Self::default()
    }

    /// An ontology holding `relations` in order; fails on a duplicate dynamic object or
    /// a name that [`check_name`] refuses (relations built field by field skip
    /// [`Relation::new`]).
    pub fn from_relations(relations: impl IntoIterator<Item = Relation>) -> Result<Self, Problem> {
        let mut out = Self::new();
        for (i, r) in relations.into_iter().enumerate() {
            for (field, name) in [
                ("dynamic", &r.dynamic),
                ("static", &r.static_object),
                ("task", &r.task),
            ] {
                check_name(&format!("ontologies[{i}].{field}"), name)?;
            }
            if let Some(first) = out.position(&r.dynamic) {
                return Err(Problem::Duplicate {
                    dynamic: r.dynamic,
                    first,
                    second: i,
                });
            }
            out.ontologies.push(r);
        }
        Ok(out)
    }

    /// Parses the design's JSON shape; the first problem found is the error.
    pub fn from_json_str(text: &str) -> Result<Self, Problem> {
        let (relations, problems) = parse_all(text);
        match problems.into_iter().next() {
            Some(p) => Err(p),
            None => Ok(Self {
                ontologies: relations,
            }),
        }
    }

    /// Every problem in `text` (empty when it is a valid ontology). A syntax error is
    /// reported alone, since nothing after it can be read.
    pub fn check_json_str(text: &str) -> Vec<Problem> {
        parse_all(text).1
    }

    /// The JSON text, one relation per line, ending with a newline.
    pub fn to_json_string(&self) -> String {
        let q = |s: &str| serde_json::Value::String(s.to_string()).to_string();
        let mut out = String::from("{\n  \"ontologies\": [");
        for (i, r) in self.ontologies.iter().enumerate() {
            out.push_str(if i == 0 { "\n" } else { ",\n" });
            out.push_str(&format!(
                "    {{\"dynamic\": {}, \"static\": {}, \"task\": {}}}",
                q(&r.dynamic),
                q(&r.static_object),
                q(&r.task)
            ));
        }
        if !self.ontologies.is_empty() {
            out.push_str("\n  ");
        }
        out.push_str("]\n}\n");
        out
    }

    /// Sets the relation for `relation.dynamic`: replaces the existing one in place, or
    /// appends when the dynamic object has none (order is kept).
    pub fn set(&mut self, relation: Relation) -> SetOutcome {
        match self.position(&relation.dynamic) {
            Some(i) if self.ontologies[i] == relation => SetOutcome::Unchanged,
            Some(i) => SetOutcome::Replaced(std::mem::replace(&mut self.ontologies[i], relation)),
            None => {
                self.ontologies.push(relation);
                SetOutcome::Added
            }
        }
    }

    /// Removes and returns the relation of `dynamic`, or `None` when it has none.
    pub fn remove(&mut self, dynamic: &str) -> Option<Relation> {
        let i = self.position(dynamic)?;
        Some(self.ontologies.remove(i))
    }

    /// All relations in order.
    pub fn relations(&self) -> &[Relation] {
        &self.ontologies
    }

    /// Number of relations.
    pub fn len(&self) -> usize {
        self.ontologies.len()
    }

    /// True when there is no relation.
    pub fn is_empty(&self) -> bool {
        self.ontologies.is_empty()
    }

    /// The relation of a dynamic object: where it lives (`static_object`) and its `task`.
    pub fn get(&self, dynamic: &str) -> Option<&Relation> {
        self.ontologies.iter().find(|r| r.dynamic == dynamic)
    }

    /// The static object a dynamic object lives on, if related.
    pub fn static_for(&self, dynamic: &str) -> Option<&str> {
        self.get(dynamic).map(|r| r.static_object.as_str())
    }

    /// The task a dynamic object serves, if related.
    pub fn task_for(&self, dynamic: &str) -> Option<&str> {
        self.get(dynamic).map(|r| r.task.as_str())
    }

    /// The dynamic objects that live on `static_object`, in ontology order.
    pub fn dynamics_on(&self, static_object: &str) -> Vec<&str> {
        self.ontologies
            .iter()
            .filter(|r| r.static_object == static_object)
            .map(|r| r.dynamic.as_str())
            .collect()
    }

    /// Every dynamic object, in ontology order.
    pub fn dynamics(&self) -> Vec<&str> {
        self.ontologies.iter().map(|r| r.dynamic.as_str()).collect()
    }

    /// Every static object named, each once, in order of first appearance.
    pub fn statics(&self) -> Vec<&str> {
        let mut out: Vec<&str> = Vec::new();
        for r in &self.ontologies {
            if !out.contains(&r.static_object.as_str()) {
                out.push(&r.static_object);
            }
        }
        out
    }

    fn position(&self, dynamic: &str) -> Option<usize> {
        self.ontologies.iter().position(|r| r.dynamic == dynamic)
    }
}

impl TryFrom<serde_json::Value> for Ontology {
    type Error = Problem;

    fn try_from(value: serde_json::Value) -> Result<Self, Problem> {
        let (relations, problems) = parse_value(&value);
        match problems.into_iter().next() {
            Some(p) => Err(p),
            None => Ok(Self {
                ontologies: relations,
            }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(d: &str, s: &str, t: &str) -> Relation {
        Relation::new(d, s, t).unwrap()
    }

    #[test]
    fn set_appends_then_replaces_in_place() {
        let mut o = Ontology::new();
        assert_eq!(
            o.set(rel("screwdriver", "table", "screwing")),
            SetOutcome::Added
        );
        assert_eq!(o.set(rel("cup", "table", "drinking")), SetOutcome::Added);
        assert_eq!(
            o.set(rel("screwdriver", "shelf", "screwing")),
            SetOutcome::Replaced(rel("screwdriver", "table", "screwing"))
        );
        assert_eq!(
            o.set(rel("cup", "table", "drinking")),
            SetOutcome::Unchanged
        );
        assert_eq!(
            o.dynamics(),
            ["screwdriver", "cup"],
            "replacing keeps the order"
        );
        assert_eq!(o.static_for("screwdriver"), Some("shelf"));
        assert_eq!(o.task_for("cup"), Some("drinking"));
        assert_eq!(o.dynamics_on("table"), ["cup"]);
        assert_eq!(o.statics(), ["shelf", "table"]);
        assert_eq!(
            o.remove("screwdriver"),
            Some(rel("screwdriver", "shelf", "screwing"))
        );
        assert_eq!(o.remove("screwdriver"), None);
        assert_eq!(o.len(), 1);
    }

    #[test]
    fn json_roundtrip_and_escaping() {
        let o = Ontology::from_relations([
            rel("cup", "dining table", "drinking"),
            rel("say \"hi\"", "shelf", "greeting"),
        ])
        .unwrap();
        let text = o.to_json_string();
        assert!(text.starts_with("{\n  \"ontologies\": [\n    {\"dynamic\": \"cup\""));
        assert_eq!(Ontology::from_json_str(&text).unwrap(), o);
        let via_serde: Ontology = serde_json::from_str(&text).unwrap();
        assert_eq!(via_serde, o);
        assert_eq!(
            serde_json::to_value(&o).unwrap()["ontologies"][0]["static"],
            "dining table"
        );
        assert_eq!(
            Ontology::new().to_json_string(),
            "{\n  \"ontologies\": []\n}\n"
        );
    }

    #[test]
    fn serde_deserialize_validates() {
        let err =
            serde_json::from_str::<Ontology>(r#"{"ontologies": [{"dynamic": "a"}]}"#).unwrap_err();
        assert!(err.to_string().contains(r#"missing key "static""#), "{err}");
        let dup = Ontology::from_relations([rel("a", "b", "c"), rel("a", "d", "e")]);
        assert!(matches!(
            dup,
            Err(Problem::Duplicate {
                first: 0,
                second: 1,
                ..
            })
        ));
    }
}
