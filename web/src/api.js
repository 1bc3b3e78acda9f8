// Thin wrappers over the semcell HTTP API (api/openapi.yaml). Every error response is
// JSON {"error": "..."}; it becomes an Error with that message.

export class ApiError extends Error {
  constructor(status, message) {
    super(message);
    this.status = status;
  }
}

export async function api(path, options = {}) {
  const res = await fetch(path, options);
  const type = res.headers.get('content-type') || '';
  const body = type.includes('application/json') ? await res.json() : await res.arrayBuffer();
  if (!res.ok) {
    throw new ApiError(res.status, (body && body.error) || `${res.status} ${res.statusText}`);
  }
  return body;
}

export function sendJson(path, method, value) {
  return api(path, {
    method,
    headers: { 'content-type': 'application/json' },
    body: JSON.stringify(value),
  });
}

// Starts a job: JSON {frame, object} or, for an upload, a multipart form.
export function startJob(kind, frame, object) {
  const path = kind === 'survey' ? '/api/survey' : '/api/reconstruct';
  if (frame.upload) {
    const form = new FormData();
    form.append('color', frame.upload.color);
    form.append('depth', frame.upload.depth);
    if (frame.upload.depthScale) form.append('depth_scale', String(frame.upload.depthScale));
    if (object) form.append('object', object);
    return api(path, { method: 'POST', body: form });
  }
  const body = { frame: frame.ref };
  if (object) body.object = object;
  return sendJson(path, 'POST', body);
}

// A cache-busting URL of a result file, so a new job's images replace the old ones.
export function resultUrl(kind, file, version) {
  return `/api/results/${kind}/${file}?v=${version}`;
}
