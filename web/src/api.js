// The gateway's /v1 API with the signed-in key (X-API-Key header); errors in plain words.

export class ApiError extends Error {
  constructor(status, message) {
    super(message);
    this.status = status;
  }
}

/** One sentence a person can act on, from an HTTP status and the server's `detail`. */
export function plainHttpError(status, detail) {
  if (status === 0) return "The server cannot be reached. Check the network; the page keeps trying.";
  if (status === 401) return "This API key is not accepted (unknown or revoked). Sign in with another key.";
  if (status === 403) return `This API key may not do that: ${detail}.`;
  if (status === 404) return `Not found: ${detail}.`;
  if (status === 409) return `Not possible now: ${detail}.`;
  if (status === 429) return "Too many requests from this key; the page slows down and retries.";
  if (status >= 400 && status < 500) return `The request was refused: ${detail}.`;
  return `The server had a problem (${detail}). Try again in a moment.`;
}

async function detailOf(response) {
  try {
    const body = await response.json();
    if (typeof body.detail === "string") return body.detail;
  } catch {
    // not JSON: use the status text
  }
  return response.statusText || `HTTP ${response.status}`;
}

export class Api {
  constructor(key) {
    this.key = key;
  }

  async request(path, { method = "GET", signal } = {}) {
    let response;
    try {
      response = await fetch(path, { method, signal, headers: { "X-API-Key": this.key } });
    } catch (err) {
      if (err.name === "AbortError") throw err;
      throw new ApiError(0, plainHttpError(0, String(err)));
    }
    if (!response.ok) {
      throw new ApiError(response.status, plainHttpError(response.status, await detailOf(response)));
    }
    return response;
  }

  async json(path, options) {
    return (await this.request(path, options)).json();
  }

  async post(path) {
    return this.json(path, { method: "POST" });
  }

  async blob(path, options) {
    return (await this.request(path, options)).blob();
  }

  async arrayBuffer(path, options) {
    return (await this.request(path, options)).arrayBuffer();
  }

  /** Server-sent events over fetch (EventSource cannot send the key): calls onEvent(name,
   *  data) per event until the stream ends; resolves then, rejects on a network error. */
  async events(path, onEvent, signal) {
    const response = await this.request(path, { signal });
    const reader = response.body.pipeThrough(new TextDecoderStream()).getReader();
    let buffer = "";
    for (;;) {
      const { value, done } = await reader.read();
      if (done) return;
      buffer += value;
      let end;
      while ((end = buffer.indexOf("\n\n")) >= 0) {
        const block = buffer.slice(0, end);
        buffer = buffer.slice(end + 2);
        let name = "message";
        const data = [];
        for (const line of block.split("\n")) {
          if (line.startsWith("event:")) name = line.slice(6).trim();
          else if (line.startsWith("data:")) data.push(line.slice(5).trimStart());
        }
        if (data.length) onEvent(name, JSON.parse(data.join("\n")));
      }
    }
  }
}

/** Save a Blob as a file through a temporary link. */
export function saveBlob(blob, filename) {
  const url = URL.createObjectURL(blob);
  const link = document.createElement("a");
  link.href = url;
  link.download = filename;
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}
