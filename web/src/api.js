// The studio server's JSON API (studio/api.hpp). The cookie set by the first load carries
// the token, so these same-origin requests need nothing more.
async function call(method, url, body) {
  const init = { method, headers: {} };
  if (body !== undefined) {
    init.headers["Content-Type"] = "application/json";
    init.body = JSON.stringify(body);
  }
  const res = await fetch(url, init);
  const json = await res.json().catch(() => ({ error: `HTTP ${res.status}` }));
  if (!res.ok) throw new Error(json.error || `HTTP ${res.status}`);
  return json;
}

export const listFiles = () => call("GET", "/api/files");
export const readFile = (path) => call("GET", `/api/file?path=${encodeURIComponent(path)}`);
export const check = (path, text) => call("POST", "/api/check", { path, text });
export const solve = (request) => call("POST", "/api/solve", request);
export const move = (request) => call("POST", "/api/move", request);
export const save = (path, text) => call("POST", "/api/save", { path, text });
