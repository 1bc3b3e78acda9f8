//! Checking the ontology's object names against the labels a model (or the synthetic
//! cell) can produce: a name no label list contains can never be found, which is worth
//! a warning but not an error (the user may be about to add the model).

use crate::Ontology;

/// Which name of a relation a warning is about. Tasks are free text, never checked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NameField {
    /// The dynamic object.
    Dynamic,
    /// The static object.
    Static,
}

impl NameField {
    /// The JSON key: `"dynamic"` or `"static"`.
    pub fn as_str(self) -> &'static str {
        match self {
            NameField::Dynamic => "dynamic",
            NameField::Static => "static",
        }
    }
}

/// A relation names an object that none of the known labels contains.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnknownName {
    /// Index of the relation in the ontology.
    pub index: usize,
    /// Which name.
    pub field: NameField,
    /// The name itself.
    pub name: String,
}

impl std::fmt::Display for UnknownName {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "ontologies[{}].{}: {:?} is not a known label",
            self.index,
            self.field.as_str(),
            self.name
        )
    }
}

impl Ontology {
    /// The dynamic and static names that `known` does not contain (exact match), in
    /// relation order. `known` is typically the detector's labels plus `surface`.
    pub fn unknown_names<S: AsRef<str>>(&self, known: &[S]) -> Vec<UnknownName> {
        let is_known = |name: &str| known.iter().any(|k| k.as_ref() == name);
        let mut out = Vec::new();
        for (index, r) in self.relations().iter().enumerate() {
            for (field, name) in [
                (NameField::Dynamic, &r.dynamic),
                (NameField::Static, &r.static_object),
            ] {
                if !is_known(name) {
                    out.push(UnknownName {
                        index,
                        field,
                        name: name.clone(),
                    });
                }
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use crate::{Ontology, Relation};

    #[test]
    fn names_missing_from_labels() {
        let o = Ontology::from_relations([
            Relation::new("cup", "dining table", "drinking").unwrap(),
            Relation::new("screwdriver", "surface", "screwing").unwrap(),
        ])
        .unwrap();
        let known = ["cup", "dining table", "surface"];
        let unknown = o.unknown_names(&known);
        assert_eq!(unknown.len(), 1);
        assert_eq!(
            unknown[0].to_string(),
            r#"ontologies[1].dynamic: "screwdriver" is not a known label"#
        );
        assert!(o.unknown_names(&["x"; 0]).len() == 4);
    }
}
