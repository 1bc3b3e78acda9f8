//! Reading job request bodies: empty, JSON (`{"frame": ..., "object": ...}`) or a
//! multipart upload (`color`, `depth` PNG files; optional `intrinsics`, `depth_scale`,
//! `object` text fields). The result is a checked [`FrameSource`].

use axum::body::Body;
use axum::extract::{FromRequest, Multipart, Request};
use axum::http::header::{CONTENT_LENGTH, CONTENT_TYPE};
use semcell_core::Intrinsics;
use serde::Deserialize;

use crate::app::App;
use crate::dto::FrameRef;
use crate::error::ApiError;
use crate::png;
use crate::service::FrameSource;

/// A job request after parsing and checking.
#[derive(Debug)]
pub struct JobBody {
    /// The frame to process.
    pub frame: FrameSource,
    /// The object asked for (reconstruction only).
    pub object: Option<String>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(default, deny_unknown_fields)]
struct JsonJob {
    frame: Option<FrameRef>,
    object: Option<String>,
}

/// Reads a job body (within the body timeout, [`App::read_deadline`]); `object` fields
/// are refused unless `with_object`.
pub async fn read_job(app: &App, req: Request, with_object: bool) -> Result<JobBody, ApiError> {
    let limit = app.config().body_limit_bytes;
    let declared = req
        .headers()
        .get(CONTENT_LENGTH)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.parse::<usize>().ok());
    if declared.is_some_and(|n| n > limit) {
        return Err(ApiError::BodyTooLarge { limit_bytes: limit });
    }
    let content_type = req
        .headers()
        .get(CONTENT_TYPE)
        .and_then(|v| v.to_str().ok())
        .unwrap_or("")
        .to_string();
    let body = if content_type.starts_with("multipart/form-data") {
        app.read_deadline(read_multipart(req, limit)).await?
    } else {
        let bytes = app
            .read_deadline(read_bytes(req.into_body(), limit))
            .await?;
        if bytes.iter().all(u8::is_ascii_whitespace) {
            JobBody {
                frame: FrameSource::Current,
                object: None,
            }
        } else if content_type.is_empty() || content_type.starts_with("application/json") {
            let job: JsonJob =
                serde_json::from_slice(&bytes).map_err(|e| ApiError::MalformedBody {
                    message: e.to_string(),
                })?;
            JobBody {
                frame: resolve_frame(app, job.frame.unwrap_or(FrameRef::Current))?,
                object: job.object,
            }
        } else {
            return Err(ApiError::UnsupportedMediaType { content_type });
        }
    };
    if body.object.is_some() && !with_object {
        return Err(ApiError::InvalidField {
            field: "object".into(),
            message: "a survey finds every static object; `object` is for reconstructions".into(),
        });
    }
    Ok(body)
}

/// The body's bytes, refusing more than `limit`.
pub async fn read_bytes(body: Body, limit: usize) -> Result<axum::body::Bytes, ApiError> {
    axum::body::to_bytes(body, limit).await.map_err(|e| {
        if is_length_limit(&e) {
            ApiError::BodyTooLarge { limit_bytes: limit }
        } else {
            ApiError::MalformedBody {
                message: e.to_string(),
            }
        }
    })
}

fn is_length_limit(e: &(dyn std::error::Error + 'static)) -> bool {
    let mut cur: Option<&(dyn std::error::Error + 'static)> = Some(e);
    while let Some(err) = cur {
        if err.to_string().contains("length limit exceeded") {
            return true;
        }
        cur = err.source();
    }
    false
}

/// Turns a [`FrameRef`] into a [`FrameSource`] with every path confined to the roots.
pub fn resolve_frame(app: &App, frame: FrameRef) -> Result<FrameSource, ApiError> {
    let roots = app.roots();
    Ok(match frame {
        FrameRef::Current => FrameSource::Current,
        FrameRef::Dataset { path, index } => FrameSource::Dataset {
            dir: roots.resolve(&path)?,
            index,
        },
        FrameRef::Files {
            color,
            depth,
            intrinsics,
            depth_scale,
        } => FrameSource::Files {
            color: roots.resolve(&color)?,
            depth: roots.resolve(&depth)?,
            intrinsics: intrinsics.map(|p| roots.resolve(&p)).transpose()?,
            depth_scale: depth_scale.map(check_depth_scale).transpose()?,
        },
    })
}

fn check_depth_scale(s: f64) -> Result<f64, ApiError> {
    if s.is_finite() && s > 0.0 {
        Ok(s)
    } else {
        Err(ApiError::InvalidField {
            field: "depth_scale".into(),
            message: format!("{s} is not a positive number of depth units per metre"),
        })
    }
}

async fn read_multipart(req: Request, limit: usize) -> Result<JobBody, ApiError> {
    let malformed = |e: axum::extract::multipart::MultipartError| {
        if e.status() == axum::http::StatusCode::PAYLOAD_TOO_LARGE {
            ApiError::BodyTooLarge { limit_bytes: limit }
        } else {
            ApiError::MalformedBody {
                message: e.body_text(),
            }
        }
    };
    let mut form =
        Multipart::from_request(req, &())
            .await
            .map_err(|e| ApiError::MalformedBody {
                message: e.body_text(),
            })?;
    let (mut color, mut depth, mut intrinsics, mut depth_scale, mut object) =
        (None, None, None, None, None);
    let mut name = String::from("upload");
    while let Some(field) = form.next_field().await.map_err(malformed)? {
        let field_name = field.name().unwrap_or("").to_string();
        match field_name.as_str() {
            "color" => {
                if let Some(f) = field.file_name() {
                    name = f.rsplit_once('.').map_or(f, |(stem, _)| stem).to_string();
                }
                let bytes = field.bytes().await.map_err(malformed)?.to_vec();
                png::PngHeader::parse(&bytes, "color")?;
                color = Some(bytes);
            }
            "depth" => {
                let bytes = field.bytes().await.map_err(malformed)?.to_vec();
                png::PngHeader::parse(&bytes, "depth")?;
                depth = Some(bytes);
            }
            "intrinsics" => {
                let text = field.text().await.map_err(malformed)?;
                let k: Intrinsics =
                    serde_json::from_str(&text).map_err(|e| ApiError::InvalidField {
                        field: "intrinsics".into(),
                        message: e.to_string(),
                    })?;
                k.validate().map_err(|e| ApiError::InvalidField {
                    field: "intrinsics".into(),
                    message: e.to_string(),
                })?;
                intrinsics = Some(k);
            }
            "depth_scale" => {
                let text = field.text().await.map_err(malformed)?;
                let s: f64 = text.trim().parse().map_err(|_| ApiError::InvalidField {
                    field: "depth_scale".into(),
                    message: format!("{text:?} is not a number"),
                })?;
                depth_scale = Some(check_depth_scale(s)?);
            }
            "object" => object = Some(field.text().await.map_err(malformed)?),
            other => return Err(ApiError::InvalidField {
                field: other.to_string(),
                message:
                    "unknown upload field; expected color, depth, intrinsics, depth_scale, object"
                        .into(),
            }),
        }
    }
    let missing = |f: &str| ApiError::InvalidField {
        field: f.into(),
        message: "missing from the upload".into(),
    };
    let color_png = color.ok_or_else(|| missing("color"))?;
    let depth_png = depth.ok_or_else(|| missing("depth"))?;
    let (w, h) = png::check_rgbd_pair(&color_png, &depth_png)?;
    if let Some(k) = &intrinsics {
        if (k.width, k.height) != (w, h) {
            return Err(ApiError::InvalidField {
                field: "intrinsics".into(),
                message: format!(
                    "intrinsics are for {}x{}, images are {w}x{h}",
                    k.width, k.height
                ),
            });
        }
    }
    Ok(JobBody {
        frame: FrameSource::Upload {
            color_png,
            depth_png,
            intrinsics,
            depth_scale,
            name,
        },
        object: object.filter(|o| !o.trim().is_empty()),
    })
}

/// The boundary of the multipart bodies of the fuzz target `server_body`.
pub const FUZZ_BOUNDARY: &str = "semcellfuzz";

/// One input of the fuzz target `server_body` (`fuzz/fuzz_targets/server_body.rs`),
/// decoded: the one reading of its format, shared by the target and the test that
/// replays its corpus.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FuzzJob<'a> {
    /// The request's `Content-Type`, `None` for no header.
    pub content_type: Option<String>,
    /// The request body.
    pub body: &'a [u8],
    /// Whether `object` is allowed ([`read_job`]'s `with_object`).
    pub with_object: bool,
}

impl<'a> FuzzJob<'a> {
    /// Decodes `data`: one mode byte, then the body. Bits 0-1 of the mode choose the
    /// content type: 0 JSON, 1 none, 2 multipart with boundary [`FUZZ_BOUNDARY`], 3 the
    /// text before the body's first NUL (the body is what follows it; without a NUL,
    /// all of it is the type and the body is empty). Bit 2 allows `object`. `None` for
    /// empty input.
    pub fn decode(data: &'a [u8]) -> Option<Self> {
        let (&mode, rest) = data.split_first()?;
        let (content_type, body) = match mode & 3 {
            0 => (Some("application/json".to_string()), rest),
            1 => (None, rest),
            2 => (
                Some(format!("multipart/form-data; boundary={FUZZ_BOUNDARY}")),
                rest,
            ),
            _ => {
                let mut parts = rest.splitn(2, |&b| b == 0);
                let ct = String::from_utf8_lossy(parts.next().unwrap_or_default()).into_owned();
                (Some(ct), parts.next().unwrap_or_default())
            }
        };
        Some(Self {
            content_type,
            body,
            with_object: mode & 4 != 0,
        })
    }
}
