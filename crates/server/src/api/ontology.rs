//! `GET /api/cell`, `GET /api/labels`, `GET /api/frames`, `GET|PUT /api/ontology`,
//! `DELETE /api/ontology/{dynamic}`.
//!
//! A relation is checked before the service sees it: names must be in the models' label
//! lists (422 otherwise) and the task a short line of text. Nothing is written when a
//! check fails.

use std::sync::Arc;

use axum::extract::{Path, Request, State};
use axum::Json;
use serde::Serialize;

use crate::api::body::read_bytes;
use crate::api::jobs::blocking;
use crate::app::App;
use crate::dto::{CellInfo, FrameOption, Labels, Relation};
use crate::error::{ApiError, ServiceError};

/// Longest name or task accepted, in characters.
pub const MAX_NAME_CHARS: usize = 80;

/// The JSON of the ontology endpoints: the design's shape.
#[derive(Debug, Clone, Serialize)]
pub struct OntologyView {
    /// The relations, in file order.
    pub ontologies: Vec<Relation>,
}

/// `GET /api/cell`: what the cell's service runs on.
pub async fn cell(State(app): State<Arc<App>>) -> Json<CellInfo> {
    Json(app.service().info())
}

/// `GET /api/labels`.
pub async fn labels(State(app): State<Arc<App>>) -> Result<Json<Labels>, ApiError> {
    let svc = app.service().clone();
    Ok(Json(blocking(move || svc.labels()).await?))
}

/// `GET /api/frames`.
pub async fn frames(State(app): State<Arc<App>>) -> Result<Json<Vec<FrameOption>>, ApiError> {
    let svc = app.service().clone();
    Ok(Json(blocking(move || svc.frames()).await?))
}

/// `GET /api/ontology`.
pub async fn list(State(app): State<Arc<App>>) -> Result<Json<OntologyView>, ApiError> {
    let svc = app.service().clone();
    let ontologies = blocking(move || svc.ontology()).await?;
    Ok(Json(OntologyView { ontologies }))
}

/// `PUT /api/ontology` with a [`Relation`]: sets (replaces or appends) it.
pub async fn set(
    State(app): State<Arc<App>>,
    req: Request,
) -> Result<Json<OntologyView>, ApiError> {
    let bytes = read_bytes(req.into_body(), app.config().body_limit_bytes).await?;
    let mut relation: Relation =
        serde_json::from_slice(&bytes).map_err(|e| ApiError::MalformedBody {
            message: e.to_string(),
        })?;
    relation.dynamic_object = check_name("dynamic", &relation.dynamic_object)?;
    relation.static_object = check_name("static", &relation.static_object)?;
    relation.task = check_name("task", &relation.task)?;
    let _write = app.ontology_writes.lock().await;
    let svc = app.service().clone();
    let ontologies = blocking(move || {
        let labels = svc.labels()?;
        check_label("dynamic", &relation.dynamic_object, &labels.dynamic_objects)?;
        check_label("static", &relation.static_object, &labels.static_objects)?;
        svc.set_relation(&relation)
    })
    .await?;
    Ok(Json(OntologyView { ontologies }))
}

/// `DELETE /api/ontology/{dynamic}`: removes the relation of that dynamic object.
pub async fn remove(
    State(app): State<Arc<App>>,
    Path(dynamic): Path<String>,
) -> Result<Json<OntologyView>, ApiError> {
    let dynamic = check_name("dynamic", &dynamic)?;
    let _write = app.ontology_writes.lock().await;
    let svc = app.service().clone();
    let ontologies = blocking(move || svc.remove_relation(&dynamic)).await?;
    Ok(Json(OntologyView { ontologies }))
}

/// Trims a name and checks it is one short printable line.
fn check_name(field: &str, value: &str) -> Result<String, ApiError> {
    let v = value.trim();
    let bad = |message: String| ApiError::InvalidField {
        field: field.to_string(),
        message,
    };
    if v.is_empty() {
        return Err(bad("must not be empty".into()));
    }
    if v.chars().count() > MAX_NAME_CHARS {
        return Err(bad(format!("longer than {MAX_NAME_CHARS} characters")));
    }
    if v.chars().any(char::is_control) {
        return Err(bad(format!("{v:?} contains control characters")));
    }
    Ok(v.to_string())
}

fn check_label(kind: &str, label: &str, known: &[String]) -> Result<(), ServiceError> {
    if known.iter().any(|k| k == label) {
        Ok(())
    } else {
        Err(ServiceError::UnknownLabel {
            kind: kind.into(),
            label: label.into(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_trimmed_and_checked() {
        assert_eq!(check_name("task", "  screwing ").unwrap(), "screwing");
        assert!(check_name("task", " ").is_err());
        assert!(check_name("task", "a\nb").is_err());
        assert!(check_name("task", &"x".repeat(81)).is_err());
        let known = vec!["table".to_string()];
        assert!(check_label("static", "table", &known).is_ok());
        assert_eq!(
            check_label("static", "tabel", &known)
                .unwrap_err()
                .to_string(),
            "unknown static label \"tabel\""
        );
    }
}
