//! The HTTP side: routes, the guard every request passes, the sessions and
//! their sweeper.

use std::collections::HashMap;
use std::hash::{BuildHasher, Hasher};
use std::panic::AssertUnwindSafe;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Instant;

use axum::body::{Body, Bytes};
use axum::extract::{DefaultBodyLimit, Path, Query, Request as HttpRequest, State};
use axum::http::{header, HeaderMap, HeaderValue, Method, StatusCode, Uri};
use axum::middleware::{self, Next};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use axum::{Json, Router};
use serde::Deserialize;

use crate::files::{download, mesh_of_file};
use crate::protocol::{Open, Opened, Request};
use crate::session::{Session, SessionError};
use crate::Config;

const INDEX_HTML: &str = include_str!("page/index.html");
const APP_JS: &str = include_str!("page/app.js");
const DRAW_JS: &str = include_str!("page/draw.js");
const APP_CSS: &str = include_str!("page/app.css");

/// What every handler shares.
pub(crate) struct Shared {
    pub(crate) config: Config,
    /// The `Host` values a request may carry (`127.0.0.1:port`,
    /// `localhost:port`, ...): anything else is a DNS-rebinding attempt.
    pub(crate) hosts: Vec<String>,
    sessions: Mutex<HashMap<String, Arc<Mutex<Session>>>>,
    /// The starting mesh's file, name and text.
    initial: (String, String),
    ids: AtomicU64,
}

impl Shared {
    pub(crate) fn new(config: Config, hosts: Vec<String>) -> Shared {
        let initial = config.initial.clone().unwrap_or_else(|| {
            let (name, text) = crate::files::SAMPLE;
            (name.to_string(), text.to_string())
        });
        Shared {
            config,
            hosts,
            sessions: Mutex::new(HashMap::new()),
            initial,
            ids: AtomicU64::new(0),
        }
    }

    /// An unguessable session name: two SipHash outputs under the
    /// process's random keys.
    fn new_id(&self) -> String {
        let n = self.ids.fetch_add(1, Ordering::Relaxed);
        let mut words = [0u64; 2];
        for (k, w) in words.iter_mut().enumerate() {
            let mut h = std::collections::hash_map::RandomState::new().build_hasher();
            h.write_u64(n);
            h.write_usize(k);
            h.write_u128(Instant::now().elapsed().as_nanos());
            *w = h.finish();
        }
        format!("{:016x}{:016x}", words[0], words[1])
    }

    fn session(&self, id: &str) -> Result<Arc<Mutex<Session>>, ApiError> {
        self.sessions
            .lock()
            .map_err(|_| ApiError::internal())?
            .get(id)
            .cloned()
            .ok_or_else(|| {
                ApiError::new(
                    StatusCode::NOT_FOUND,
                    "no such session (it may have timed out): reload the page",
                )
            })
    }

    fn forget(&self, id: &str) {
        if let Ok(mut sessions) = self.sessions.lock() {
            sessions.remove(id);
        }
    }

    /// Drops the sessions idle for longer than the timeout; their meshes
    /// go with them.
    pub(crate) fn sweep(&self) -> usize {
        let timeout = self.config.session_timeout;
        let Ok(mut sessions) = self.sessions.lock() else {
            return 0;
        };
        let before = sessions.len();
        sessions.retain(|_, s| match s.try_lock() {
            Ok(s) => s.last_used().elapsed() < timeout,
            // In use right now: not idle.
            Err(std::sync::TryLockError::WouldBlock) => true,
            Err(std::sync::TryLockError::Poisoned(_)) => false,
        });
        before - sessions.len()
    }

    pub(crate) fn session_count(&self) -> usize {
        self.sessions.lock().map_or(0, |s| s.len())
    }
}

/// An error reply: a status and a message the page shows.
#[derive(Debug)]
pub(crate) struct ApiError {
    status: StatusCode,
    message: String,
}

impl ApiError {
    fn new(status: StatusCode, message: impl Into<String>) -> ApiError {
        ApiError {
            status,
            message: message.into(),
        }
    }

    fn internal() -> ApiError {
        ApiError::new(
            StatusCode::INTERNAL_SERVER_ERROR,
            "internal error: the session was lost; reload the page",
        )
    }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        let body = serde_json::json!({ "error": self.message });
        (self.status, Json(body)).into_response()
    }
}

impl From<SessionError> for ApiError {
    fn from(e: SessionError) -> ApiError {
        let status = match e {
            SessionError::Behind { .. } => StatusCode::CONFLICT,
            SessionError::NoVertex(_) | SessionError::NotFinite => StatusCode::BAD_REQUEST,
        };
        ApiError::new(status, e.to_string())
    }
}

pub(crate) fn router(shared: Arc<Shared>) -> Router {
    let request_limit = shared.config.max_request;
    let upload_limit = shared.config.max_upload;
    Router::new()
        .route(
            "/",
            get(|| async { page(INDEX_HTML, "text/html; charset=utf-8") }),
        )
        .route(
            "/app.js",
            get(|| async { page(APP_JS, "text/javascript; charset=utf-8") }),
        )
        .route(
            "/draw.js",
            get(|| async { page(DRAW_JS, "text/javascript; charset=utf-8") }),
        )
        .route(
            "/app.css",
            get(|| async { page(APP_CSS, "text/css; charset=utf-8") }),
        )
        .route(
            "/api/session",
            post(open).layer(DefaultBodyLimit::max(request_limit)),
        )
        .route(
            "/api/session/{id}",
            post(act).layer(DefaultBodyLimit::max(request_limit)),
        )
        .route(
            "/api/session/{id}/load",
            post(load).layer(DefaultBodyLimit::max(upload_limit)),
        )
        .route(
            "/api/session/{id}/close",
            post(close).layer(DefaultBodyLimit::max(request_limit)),
        )
        .route("/api/session/{id}/download/{file}", get(fetch))
        .fallback(|| async { ApiError::new(StatusCode::NOT_FOUND, "no such page") })
        .layer(middleware::from_fn_with_state(shared.clone(), guard))
        .with_state(shared)
}

fn page(text: &'static str, kind: &'static str) -> Response {
    (
        [
            (header::CONTENT_TYPE, kind),
            (header::CACHE_CONTROL, "no-cache"),
        ],
        text,
    )
        .into_response()
}

/// Every request: the `Host` must be this server's (a page on another
/// site that rebinds its name to 127.0.0.1 is refused), a state-changing
/// request's `Origin` must be this server's page, and a body announced
/// larger than the largest upload is refused before it is read.
async fn guard(State(shared): State<Arc<Shared>>, request: HttpRequest, next: Next) -> Response {
    let headers = request.headers();
    let host = headers
        .get(header::HOST)
        .and_then(|h| h.to_str().ok())
        .unwrap_or("");
    if !shared.hosts.iter().any(|h| h.eq_ignore_ascii_case(host)) {
        return ApiError::new(
            StatusCode::FORBIDDEN,
            format!("this server answers only to {}", shared.hosts.join(", ")),
        )
        .into_response();
    }
    if request.method() != Method::GET && request.method() != Method::HEAD {
        if let Some(origin) = headers.get(header::ORIGIN) {
            let ok = origin.to_str().ok().is_some_and(|o| {
                shared
                    .hosts
                    .iter()
                    .any(|h| o.eq_ignore_ascii_case(&format!("http://{h}")))
            });
            if !ok {
                return ApiError::new(
                    StatusCode::FORBIDDEN,
                    "requests from other sites' pages are refused",
                )
                .into_response();
            }
        }
    }
    if let Some(length) = content_length(headers) {
        if length > shared.config.max_upload as u64 {
            return ApiError::new(
                StatusCode::PAYLOAD_TOO_LARGE,
                format!(
                    "a body of {length} bytes is over the limit of {} bytes",
                    shared.config.max_upload
                ),
            )
            .into_response();
        }
    }
    let mut response = next.run(request).await;
    let h = response.headers_mut();
    h.insert(
        header::X_CONTENT_TYPE_OPTIONS,
        HeaderValue::from_static("nosniff"),
    );
    h.insert(
        header::HeaderName::from_static("x-frame-options"),
        HeaderValue::from_static("DENY"),
    );
    response
}

fn content_length(headers: &HeaderMap) -> Option<u64> {
    headers
        .get(header::CONTENT_LENGTH)?
        .to_str()
        .ok()?
        .parse()
        .ok()
}

fn parse<T: for<'de> Deserialize<'de>>(body: &Bytes) -> Result<T, ApiError> {
    if body.is_empty() {
        return serde_json::from_slice(b"{}")
            .map_err(|e| ApiError::new(StatusCode::BAD_REQUEST, format!("bad request: {e}")));
    }
    serde_json::from_slice(body)
        .map_err(|e| ApiError::new(StatusCode::BAD_REQUEST, format!("bad request: {e}")))
}

/// Runs `work` on a session off the async threads (a refinement slice can
/// take a quarter of a second), and turns a panic into an error reply that
/// drops the session, so one bad request never takes the server down.
async fn on_session<T: Send + 'static>(
    shared: &Arc<Shared>,
    id: &str,
    work: impl FnOnce(&mut Session) -> Result<T, ApiError> + Send + 'static,
) -> Result<T, ApiError> {
    let session = shared.session(id)?;
    let joined = tokio::task::spawn_blocking(move || {
        let mut guard = session.lock().map_err(|_| ApiError::internal())?;
        std::panic::catch_unwind(AssertUnwindSafe(|| work(&mut guard)))
            .unwrap_or_else(|_| Err(ApiError::internal()))
    })
    .await;
    match joined {
        Ok(Ok(v)) => Ok(v),
        Ok(Err(e)) => {
            if e.status == StatusCode::INTERNAL_SERVER_ERROR {
                shared.forget(id);
            }
            Err(e)
        }
        Err(_) => {
            shared.forget(id);
            Err(ApiError::internal())
        }
    }
}

async fn open(State(shared): State<Arc<Shared>>, body: Bytes) -> Result<Response, ApiError> {
    let request: Open = parse(&body)?;
    let capacity = shared.config.max_sessions;
    if shared.session_count() >= capacity {
        shared.sweep();
        if shared.session_count() >= capacity {
            return Err(ApiError::new(
                StatusCode::SERVICE_UNAVAILABLE,
                format!("{capacity} sessions are open; close a page or wait for one to time out"),
            ));
        }
    }
    let session = match request.fork {
        Some(from) => {
            on_session(&shared, &from, |s| {
                Ok(Session::new(s.mesh().clone(), s.name().to_string()))
            })
            .await?
        }
        None => {
            let (name, text) = shared.initial.clone();
            tokio::task::spawn_blocking(move || {
                mesh_of_file(&name, &text)
                    .map(|mesh| Session::new(mesh, name))
                    .map_err(|e| ApiError::new(StatusCode::UNPROCESSABLE_ENTITY, e))
            })
            .await
            .map_err(|_| ApiError::internal())??
        }
    };
    let id = shared.new_id();
    let session = Arc::new(Mutex::new(session));
    shared
        .sessions
        .lock()
        .map_err(|_| ApiError::internal())?
        .insert(id.clone(), session);
    let (name, reply) = on_session(&shared, &id, |s| Ok((s.name().to_string(), s.full()))).await?;
    Ok(Json(Opened { id, name, reply }).into_response())
}

async fn act(
    State(shared): State<Arc<Shared>>,
    Path(id): Path<String>,
    body: Bytes,
) -> Result<Response, ApiError> {
    let request: Request = parse(&body)?;
    let reply = on_session(&shared, &id, move |s| Ok(s.apply(request)?)).await?;
    Ok(Json(reply).into_response())
}

#[derive(Deserialize)]
struct LoadQuery {
    name: String,
}

/// The query is read after the body (by hand), so that a bad query still
/// reads the whole body and the connection stays usable.
async fn load(
    State(shared): State<Arc<Shared>>,
    Path(id): Path<String>,
    uri: Uri,
    body: Bytes,
) -> Result<Response, ApiError> {
    let Query(query) = Query::<LoadQuery>::try_from_uri(&uri).map_err(|_| {
        ApiError::new(
            StatusCode::BAD_REQUEST,
            "name the file: /api/session/ID/load?name=FILE.poly",
        )
    })?;
    let text = String::from_utf8(body.to_vec())
        .map_err(|_| ApiError::new(StatusCode::BAD_REQUEST, "the file is not UTF-8 text"))?;
    let name = query.name;
    let most = shared.config.max_vertices;
    let reply = on_session(&shared, &id, move |s| {
        let mesh = mesh_of_file(&name, &text)
            .map_err(|e| ApiError::new(StatusCode::UNPROCESSABLE_ENTITY, e))?;
        if mesh.vertex_count() > most {
            return Err(ApiError::new(
                StatusCode::UNPROCESSABLE_ENTITY,
                format!(
                    "{name} has {} vertices; the page opens meshes of up to {most} (--max-vertices)",
                    mesh.vertex_count()
                ),
            ));
        }
        Ok(s.load(mesh, name))
    })
    .await?;
    Ok(Json(reply).into_response())
}

async fn close(State(shared): State<Arc<Shared>>, Path(id): Path<String>) -> StatusCode {
    shared.forget(&id);
    StatusCode::NO_CONTENT
}

async fn fetch(
    State(shared): State<Arc<Shared>>,
    Path((id, file)): Path<(String, String)>,
) -> Result<Response, ApiError> {
    let (stem, extension) = file.rsplit_once('.').ok_or_else(|| {
        ApiError::new(
            StatusCode::NOT_FOUND,
            "ask for mesh.node, mesh.ele, mesh.poly or mesh.svg",
        )
    })?;
    let extension = extension.to_string();
    let stem = stem.to_string();
    let (kind, text) = on_session(&shared, &id, move |s| {
        download(s.mesh(), &extension).ok_or_else(|| {
            ApiError::new(
                StatusCode::NOT_FOUND,
                "ask for mesh.node, mesh.ele, mesh.poly or mesh.svg",
            )
        })
    })
    .await?;
    let safe: String = stem
        .chars()
        .filter(|c| c.is_ascii_alphanumeric() || "-_".contains(*c))
        .take(64)
        .collect();
    let content_type = if kind == "svg" {
        "image/svg+xml"
    } else {
        "text/plain; charset=utf-8"
    };
    let disposition = format!(
        "attachment; filename=\"{}.{kind}\"",
        if safe.is_empty() { "mesh" } else { &safe }
    );
    Ok((
        [
            (header::CONTENT_TYPE, content_type.to_string()),
            (header::CONTENT_DISPOSITION, disposition),
        ],
        Body::from(text),
    )
        .into_response())
}
