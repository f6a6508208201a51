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

  async request(path, { method = "GET", signal, json } = {}) {
    const headers = { "X-API-Key": this.key };
    if (json !== undefined) headers["Content-Type"] = "application/json";
    let response;
    try {
      response = await fetch(path, { method, signal, headers,
        body: json === undefined ? undefined : JSON.stringify(json) });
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

  async post(path, json) {
    return this.json(path, { method: "POST", json });
  }

  /** PUT a File as the request body; onProgress(fraction sent). Resolves with the JSON answer. */
  put(path, file, onProgress) {
    return new Promise((resolve, reject) => {
      const xhr = new XMLHttpRequest();  // fetch reports no upload progress
      xhr.open("PUT", path);
      xhr.setRequestHeader("X-API-Key", this.key);
      xhr.setRequestHeader("Content-Type", "application/octet-stream");
      xhr.upload.onprogress = (e) => e.lengthComputable && onProgress(e.loaded / e.total);
      xhr.onload = () => {
        let body = {};
        try {
          body = JSON.parse(xhr.responseText);
        } catch {
          // not JSON: the status says it
        }
        if (xhr.status >= 200 && xhr.status < 300) resolve(body);
        else reject(new ApiError(xhr.status, plainHttpError(xhr.status, body.detail ?? xhr.statusText)));
      };
      xhr.onerror = () => reject(new ApiError(0, plainHttpError(0, "network error")));
      xhr.send(file);
    });
  }

  /** GET a file the gateway may still be making: while it answers 202 (an export a worker
   *  makes), ask again after its Retry-After (0.5-10 s), for at most maxWaitS seconds. */
  async file(path, { signal, maxWaitS = 600, sleep = waitSeconds } = {}) {
    const deadline = Date.now() + maxWaitS * 1000;
    for (;;) {
      const response = await this.request(path, { signal });
      if (response.status !== 202) return response;
      if (Date.now() >= deadline) {
        throw new ApiError(202, "The file is still being made. Try again in a few minutes.");
      }
      const after = Number(response.headers.get("Retry-After"));
      await sleep(Math.min(Math.max(Number.isFinite(after) && after > 0 ? after : 2, 0.5), 10));
    }
  }

  async blob(path, options) {
    return (await this.file(path, options)).blob();
  }

  async arrayBuffer(path, options) {
    return (await this.file(path, options)).arrayBuffer();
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

function waitSeconds(s) {
  return new Promise((resolve) => setTimeout(resolve, s * 1000));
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
