// The jobs list: newest first, per-stage progress, elapsed time and estimate; polled with
// back-off (fast while something runs or changes, slower while nothing does).
import { FINAL_STATES, STAGE_NAMES, STATE_WORDS, duration, h, jobElapsed, jobProblem,
  stageRemaining } from "./format.js";

const FAST_MS = 1000;
const SLOW_MS = 15000;
const ERROR_MAX_MS = 30000;

/** One labelled progress bar per stage of the job's plan. */
export function stageBars(job) {
  return h("ol", { class: "stages", "aria-label": "Stages" }, job.plan.map((name) => {
    const stage = job.stages[name];
    const state = stage?.state ?? "pending";
    const pct = Math.round((state === "done" ? 1 : stage?.progress ?? 0) * 100);
    const label = `${STAGE_NAMES[name] ?? name}: ${state === "pending" ? "waiting" : (STATE_WORDS[state] ?? state).toLowerCase()}`;
    return h("li", { class: `stage stage-${state}`, "data-stage": name },
      h("span", { class: "stage-name" }, STAGE_NAMES[name] ?? name),
      h("progress", { max: "100", value: String(pct), "aria-label": `${label}, ${pct} %` }),
      h("span", { class: "stage-pct" }, state === "failed" ? "failed" : `${pct} %`));
  }));
}

/** "12 s, about 30 s left" for a running job; the total for a final one. */
export function timing(job, now = Date.now()) {
  const elapsed = duration(jobElapsed(job, now));
  if (FINAL_STATES.has(job.state)) return `took ${elapsed}`;
  const left = stageRemaining(job.stages[job.current_stage], now);
  return left == null ? `${elapsed} so far` : `${elapsed} so far, about ${duration(left)} left in this stage`;
}

function jobRow(job) {
  const problem = jobProblem(job);
  return h("li", { class: `job job-${job.state}`, "data-job": job.id },
    h("div", { class: "job-head" },
      h("a", { class: "job-link", href: `#/jobs/${job.id}` }, `Job ${job.id}`),
      h("span", { class: `badge badge-${job.state}`, "data-state": job.state }, STATE_WORDS[job.state]),
      h("span", { class: "job-time" }, timing(job)),
      h("time", { class: "job-created", datetime: job.created_at },
        new Date(job.created_at).toLocaleString())),
    stageBars(job),
    problem && h("p", { class: "problem" }, `${problem.headline} ${problem.advice}`));
}

/** Upload a recording archive and queue its reconstruction (upload scope); then its page. */
function uploadPanel(api, announce) {
  const file = h("input", { type: "file", id: "recording-file", required: true, accept: ".tar,.zst,.zip" });
  const label = h("input", { type: "text", id: "recording-label", maxlength: "200", placeholder: "e.g. kiosk 3, visitor 12" });
  const sex = h("select", { id: "recording-sex" }, h("option", { value: "" }, "From the recording"),
    h("option", { value: "female" }, "Female"), h("option", { value: "male" }, "Male"));
  const bar = h("progress", { max: "100", value: "0", hidden: true, "aria-label": "Upload progress" });
  const status = h("p", { class: "muted", role: "status", id: "upload-status" });
  const button = h("button", { type: "submit", id: "upload" }, "Upload and reconstruct");
  const form = h("form", { id: "upload-form", class: "upload", onsubmit: async (e) => {
    e.preventDefault();
    const archive = file.files[0];
    if (!archive) return;
    button.disabled = true;
    bar.hidden = false;
    try {
      const body = { label: label.value.trim() || null };
      if (sex.value) body.subject_sex = sex.value;
      const session = await api.post("/v1/sessions", body);
      status.textContent = `Uploading ${archive.name}…`;
      await api.put(`/v1/sessions/${session.id}/recording`, archive, (f) => {
        bar.value = Math.round(f * 100);
      });
      status.textContent = "Checking the recording…";
      const job = await api.post(`/v1/sessions/${session.id}/finalise`);
      announce("Recording uploaded, job queued");
      location.hash = `#/jobs/${job.id}`;
    } catch (err) {
      status.textContent = err.message;
      button.disabled = false;
      bar.hidden = true;
    }
  } },
  h("label", { for: "recording-file" }, "Recording (.tar, .tar.zst or .zip)"), file,
  h("label", { for: "recording-label" }, "Label"), label,
  h("label", { for: "recording-sex" }, "Body model"), sex,
  button, bar);
  return h("details", { class: "panel" }, h("summary", {}, h("h2", { class: "inline" }, "New reconstruction")),
    h("p", { class: "muted" }, "For small recordings; capture kiosks upload large ones resumably (tus)."),
    form, status);
}

export function jobsView(api, root, announce, can) {
  let delay = FAST_MS;
  let timer = null;
  let last = "";
  let stopped = false;
  const state = h("select", { id: "state-filter", onchange: () => refresh(true) },
    ["", "queued", "running", "succeeded", "failed", "cancelled"].map((s) =>
      h("option", { value: s }, s ? STATE_WORDS[s] : "All")));
  const list = h("ul", { class: "jobs", "aria-label": "Jobs" });
  const status = h("p", { class: "status", role: "status" }, "Loading jobs…");
  const banner = h("p", { class: "error", role: "alert", hidden: true });
  root.replaceChildren(
    can.upload ? uploadPanel(api, announce) : "",
    h("section", { class: "panel" },
      h("div", { class: "row" },
        h("h1", {}, "Jobs"),
        h("label", { for: "state-filter", class: "filter" }, "Show ", state)),
      banner, status, list));

  async function refresh(now = false) {
    clearTimeout(timer);
    if (stopped) return;
    if (document.hidden && !now) {
      timer = setTimeout(refresh, SLOW_MS);
      return;
    }
    try {
      const query = state.value ? `&state=${state.value}` : "";
      const page = await api.json(`/v1/jobs?limit=50${query}`);
      banner.hidden = true;
      const body = JSON.stringify(page.items);
      const active = page.items.some((j) => !FINAL_STATES.has(j.state));
      if (body !== last) {
        if (last) announce("Jobs updated");
        last = body;
        delay = FAST_MS;
      } else {
        delay = active ? FAST_MS : Math.min(delay * 1.5, SLOW_MS);
      }
      const focused = document.activeElement?.closest?.(".job")?.dataset.job;
      list.replaceChildren(...page.items.map(jobRow));
      if (focused) list.querySelector(`.job[data-job="${focused}"] .job-link`)?.focus();  // keep the keyboard's place
      status.textContent = page.total === 0 ? "No jobs yet. Upload a recording with the capture client or the API."
        : `${page.total} job${page.total === 1 ? "" : "s"}${page.total > page.items.length ? `, newest ${page.items.length} shown` : ""}.`;
    } catch (err) {
      banner.textContent = err.message;
      banner.hidden = false;
      delay = Math.min(Math.max(delay * 2, 2000), ERROR_MAX_MS);
    }
    if (!stopped) timer = setTimeout(refresh, delay);
  }

  refresh(true);
  return () => {
    stopped = true;
    clearTimeout(timer);
  };
}
