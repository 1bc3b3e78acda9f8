use serde::{Deserialize, Serialize};

use crate::Problem;

/// One relation of the ontology: the dynamic object (a tool or part) is found on or in
/// the static object, and serves the task.
///
/// In JSON: `{"dynamic": "screwdriver", "static": "table", "task": "screwing"}`.
/// Names are class labels (as a detector or the synthetic cell names them), compared
/// exactly, case included.
#[derive(Debug, Clone, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Relation {
    /// The dynamic object's class, e.g. `"screwdriver"`.
    pub dynamic: String,
    /// The static object's class where it lives, e.g. `"table"` or `"surface"`.
    #[serde(rename = "static")]
    pub static_object: String,
    /// The task it serves, e.g. `"screwing"`.
    pub task: String,
}

impl Relation {
    /// A relation from its three names; each must be non-empty after trimming, and is
    /// stored trimmed.
    pub fn new(
        dynamic: impl AsRef<str>,
        static_object: impl AsRef<str>,
        task: impl AsRef<str>,
    ) -> Result<Self, Problem> {
        let name = |value: &str, field: &str| {
            let value = value.trim();
            if value.is_empty() {
                Err(Problem::EmptyName { at: field.into() })
            } else {
                Ok(value.to_string())
            }
        };
        Ok(Self {
            dynamic: name(dynamic.as_ref(), "dynamic")?,
            static_object: name(static_object.as_ref(), "static")?,
            task: name(task.as_ref(), "task")?,
        })
    }
}

impl std::fmt::Display for Relation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} -> {} ({})",
            self.dynamic, self.static_object, self.task
        )
    }
}

/// What [`crate::Ontology::set`] did.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum SetOutcome {
    /// The dynamic object had no relation; the new one was appended.
    Added,
    /// The dynamic object's relation was replaced in place; this is the old one.
    Replaced(Relation),
    /// The same relation was already there.
    Unchanged,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn new_trims_and_rejects_empty() {
        let r = Relation::new(" cup ", "dining table", "drinking").unwrap();
        assert_eq!(r.dynamic, "cup");
        assert_eq!(r.to_string(), "cup -> dining table (drinking)");
        let err = Relation::new("cup", "  ", "drinking").unwrap_err();
        assert_eq!(err.to_string(), "static: empty name");
    }
}
