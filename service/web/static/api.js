// Requests to the snowdem API: JSON in and out, problem+json errors as thrown
// ApiError, and the server's token, asked for once and kept in this tab.
const kTokenKey = "snowdem.token";

export class ApiError extends Error {
  constructor(status, problem) {
    super(problem?.detail || problem?.title || `HTTP ${status}`);
    this.status = status;
    this.problem = problem || {};
  }
}

export function token() { return sessionStorage.getItem(kTokenKey) || ""; }
export function set_token(value) {
  if (value) sessionStorage.setItem(kTokenKey, value);
  else sessionStorage.removeItem(kTokenKey);
}

let ask_token = async () => false;
/// The page's way to ask for a token (a dialog); answers whether one was given.
export function on_token_needed(ask) { ask_token = ask; }

/// fetch() with the token on writes; asks for the token once on a 401 and retries.
export async function request(method, path, { body, accept } = {}) {
  for (let attempt = 0; ; ++attempt) {
    const headers = {};
    if (accept) headers["Accept"] = accept;
    if (body !== undefined) headers["Content-Type"] = "application/json";
    if (method !== "GET" && token()) headers["Authorization"] = `Bearer ${token()}`;
    const res = await fetch(path, { method, headers, body: body === undefined ? undefined : JSON.stringify(body) });
    if (res.status === 401 && attempt === 0 && (await ask_token())) continue;
    return res;
  }
}

async function problem_of(res) {
  try { return await res.json(); } catch { return { title: res.statusText }; }
}

/// The JSON answer of a 2xx response; throws ApiError otherwise.
export async function json(method, path, body) {
  const res = await request(method, path, { body });
  if (!res.ok) throw new ApiError(res.status, await problem_of(res));
  if (res.status === 204) return null;
  return res.json();
}

/// The body of a 2xx response as a Blob; throws ApiError otherwise.
export async function blob(path, accept) {
  const res = await request("GET", path, { accept });
  if (!res.ok) throw new ApiError(res.status, await problem_of(res));
  return res.blob();
}

/// True when the server has no such route or method (a server older than the page).
export function unsupported(err) {
  return err instanceof ApiError && (err.status === 405 || (err.status === 404 && err.problem.type?.endsWith("/no-route")));
}
