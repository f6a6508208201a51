// The dashboard's entry: sign in with an API key (kept in sessionStorage for this tab), then
// a hash router over the jobs list (#/jobs) and a job's page (#/jobs/<id>).
import { Api } from "./api.js";
import { h } from "./format.js";
import { jobView } from "./job.js";
import { jobsView } from "./jobs.js";

const KEY_ITEM = "delta-api-key";
const main = document.getElementById("main");
const who = document.getElementById("who");
const live = document.getElementById("live");
let leave = () => {};

const announce = (text) => {
  live.textContent = text;
};

function signInView(message = "") {
  leave();
  leave = () => {};
  who.replaceChildren();
  const input = h("input", { id: "api-key", name: "api-key", type: "password", required: true,
    autocomplete: "off", spellcheck: "false", placeholder: "dk_…", "aria-describedby": "key-help" });
  const error = h("p", { class: "error", role: "alert", id: "sign-in-error", hidden: !message }, message);
  const form = h("form", { id: "sign-in", class: "panel narrow", onsubmit: async (e) => {
    e.preventDefault();
    const key = input.value.trim();
    try {
      await signIn(key);
    } catch (err) {
      error.textContent = err.message;
      error.hidden = false;
      input.focus();
    }
  } },
  h("h1", {}, "Sign in"),
  h("label", { for: "api-key" }, "API key"),
  input,
  h("p", { class: "muted", id: "key-help" },
    "A key with the read scope shows jobs and avatars; with upload you may also cancel and retry jobs. ",
    "Create one with ", h("code", {}, "delta keys create NAME --scope read"), ". ",
    "It is kept only in this browser tab."),
  error,
  h("button", { type: "submit" }, "Sign in"));
  main.replaceChildren(form);
  input.focus();
}

async function signIn(key) {
  const api = new Api(key);
  const me = await api.json("/v1/me");
  sessionStorage.setItem(KEY_ITEM, key);
  const scopes = new Set(me.scopes);
  const can = {
    read: scopes.has("read") || scopes.has("admin"),
    upload: scopes.has("upload") || scopes.has("admin"),
  };
  who.replaceChildren(
    h("span", { id: "key-name" }, `${me.name} (${me.scopes.join(", ")})`),
    h("button", { type: "button", id: "sign-out", onclick: () => {
      sessionStorage.removeItem(KEY_ITEM);
      signInView();
    } }, "Sign out"));
  window.onhashchange = () => route(api, can);
  route(api, can);
}

function route(api, can) {
  leave();
  const match = /^#\/jobs\/([0-9a-f]+)$/.exec(location.hash);
  leave = match ? jobView(api, main, match[1], can, announce) : jobsView(api, main, announce, can);
  if (!match && location.hash !== "#/jobs") history.replaceState(null, "", "#/jobs");
  main.focus({ preventScroll: true });
}

const saved = sessionStorage.getItem(KEY_ITEM);
if (saved) {
  signIn(saved).catch((err) => {
    sessionStorage.removeItem(KEY_ITEM);
    signInView(err.message);
  });
} else {
  signInView();
}
