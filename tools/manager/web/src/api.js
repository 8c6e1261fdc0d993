// The robot's Manager API (docs/manager-api.md) with the run's token. The token comes once in
// the URL the process prints (?token=...), is kept in sessionStorage (this tab only) and taken
// out of the address bar so that it does not end up in a screenshot or a bookmark.
const KEY = 'activa.manager.token';

export function takeToken() {
  const url = new URL(location.href);
  const given = url.searchParams.get('token');
  if (given) {
    sessionStorage.setItem(KEY, given);
    url.searchParams.delete('token');
    history.replaceState(null, '', url.pathname + url.search + url.hash);
  }
  return sessionStorage.getItem(KEY) || '';
}

export function setToken(t) {
  sessionStorage.setItem(KEY, t);
}

export class ApiError extends Error {
  constructor(status, message, body) {
    super(message);
    this.status = status;
    this.body = body;
  }
}

export class Api {
  constructor(token, onRefused) {
    this.token = token;
    this.onRefused = onRefused;  // a 401: the badge says so
  }

  headers(extra) {
    return { Authorization: `Bearer ${this.token}`, ...extra };
  }

  // The answer's JSON (or text, for a behaviour file); an ApiError for 4xx/5xx carries the
  // server's message and body (a rejected file's diagnostics).
  async call(method, path, body) {
    const init = { method, headers: this.headers(), cache: 'no-store' };
    if (body !== undefined) {
      if (typeof body === 'string') {
        init.body = body;
        init.headers['Content-Type'] = 'text/yaml; charset=utf-8';
      } else {
        init.body = JSON.stringify(body);
        init.headers['Content-Type'] = 'application/json';
      }
    }
    const res = await fetch(`/api/v1${path}`, init);
    if (res.status === 401 && this.onRefused) this.onRefused();
    const type = res.headers.get('Content-Type') || '';
    const data = type.includes('json') ? await res.json() : await res.text();
    if (!res.ok && !(res.status === 422 && typeof data === 'object'))
      throw new ApiError(res.status, (data && data.error) || `${method} ${path}: ${res.status}`, data);
    return data;
  }

  get(path) { return this.call('GET', path); }
  post(path, body) { return this.call('POST', path, body ?? {}); }
  put(path, body) { return this.call('PUT', path, body); }
  del(path) { return this.call('DELETE', path); }
}
