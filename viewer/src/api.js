// The HTTP API as the page uses it: JSON in and out, the API key as a Bearer header, problems as errors.

const KEY_NAME = 'swivel_key';

/** The API key of this tab (sessionStorage, else the cookie the key prompt set), or null. */
export function apiKey() {
  const stored = sessionStorage.getItem(KEY_NAME);
  if (stored) return stored;
  const cookie = document.cookie.split('; ').find((c) => c.startsWith(KEY_NAME + '='));
  return cookie ? decodeURIComponent(cookie.slice(KEY_NAME.length + 1)) : null;
}

/** An RFC 9457 problem answered by the API: `detail` is what the page shows. */
export class ApiProblem extends Error {
  constructor(status, body) {
    super(body && body.detail ? body.detail : `HTTP ${status}`);
    this.status = status;
    this.body = body || {};
    this.kind = (this.body.type || '').replace('/problems/', '');
  }
}

/** POST (or GET when body is undefined) a path relative to the page's base (the app's root). */
export async function call(path, body) {
  const headers = { accept: 'application/json' };
  const key = apiKey();
  if (key) headers.authorization = `Bearer ${key}`;
  const init = { method: body === undefined ? 'GET' : 'POST', headers };
  if (body !== undefined) {
    headers['content-type'] = 'application/json';
    init.body = JSON.stringify(body);
  }
  const response = await fetch(new URL(path, document.baseURI), init);
  const text = await response.text();
  let parsed = null;
  try {
    parsed = text ? JSON.parse(text) : null;
  } catch {
    parsed = { detail: text.slice(0, 200) };
  }
  if (!response.ok) throw new ApiProblem(response.status, parsed);
  return parsed;
}
