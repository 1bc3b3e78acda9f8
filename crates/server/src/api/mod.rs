//! Request handlers, one module per group of routes, and the two catch-alls that keep
//! every error response JSON.

pub mod body;
pub mod jobs;
pub mod live;
pub mod ontology;
pub mod results;

use axum::http::header::CONTENT_TYPE;
use axum::http::Uri;
use axum::response::Response;

use crate::error::{json_error, ApiError};

/// Any unknown route: 404 with a JSON message.
pub async fn no_route(uri: Uri) -> ApiError {
    ApiError::NoRoute {
        path: uri.path().to_string(),
    }
}

/// Rewrites error responses that are not JSON (axum's own 405, 413, extractor
/// rejections) into `{"error": ...}`, keeping the status.
pub async fn json_errors(res: Response) -> Response {
    let status = res.status();
    let is_json = res
        .headers()
        .get(CONTENT_TYPE)
        .is_some_and(|v| v.as_bytes().starts_with(b"application/json"));
    if !(status.is_client_error() || status.is_server_error()) || is_json {
        return res;
    }
    let text = axum::body::to_bytes(res.into_body(), 4096)
        .await
        .ok()
        .and_then(|b| String::from_utf8(b.to_vec()).ok())
        .filter(|t| !t.trim().is_empty())
        .unwrap_or_else(|| status.canonical_reason().unwrap_or("error").to_string());
    json_error(status, text.trim())
}
