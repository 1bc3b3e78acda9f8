//! The web page, embedded in the binary: `web/dist/` as built by `npm run build` in
//! `web/` (committed, so a fresh machine needs no npm), and the OpenAPI description.

use axum::extract::Path;
use axum::http::header::{CACHE_CONTROL, CONTENT_TYPE};
use axum::response::{IntoResponse, Response};

use crate::error::ApiError;

/// `web/dist/index.html`.
pub const INDEX_HTML: &str = include_str!("../../../web/dist/index.html");
/// `web/dist/app.js`: the bundled, minified page script (three.js included).
pub const APP_JS: &str = include_str!("../../../web/dist/app.js");
/// `web/dist/app.css`.
pub const APP_CSS: &str = include_str!("../../../web/dist/app.css");
/// `api/openapi.yaml`: the API description, checked against the routes by a test.
pub const OPENAPI_YAML: &str = include_str!("../../../api/openapi.yaml");

/// The embedded assets by file name, with their content types.
pub const ASSETS: [(&str, &str, &str); 2] = [
    ("app.js", "text/javascript; charset=utf-8", APP_JS),
    ("app.css", "text/css; charset=utf-8", APP_CSS),
];

/// `GET /`.
pub async fn index() -> Response {
    text("text/html; charset=utf-8", INDEX_HTML)
}

/// `GET /assets/{file}`.
pub async fn asset(Path(file): Path<String>) -> Result<Response, ApiError> {
    ASSETS
        .iter()
        .find(|(name, _, _)| *name == file)
        .map(|(_, content_type, body)| text(content_type, body))
        .ok_or(ApiError::NoRoute {
            path: format!("/assets/{file}"),
        })
}

/// `GET /api/openapi.yaml`.
pub async fn openapi() -> Response {
    text("application/yaml", OPENAPI_YAML)
}

fn text(content_type: &'static str, body: &'static str) -> Response {
    (
        [(CONTENT_TYPE, content_type), (CACHE_CONTROL, "no-cache")],
        body,
    )
        .into_response()
}
