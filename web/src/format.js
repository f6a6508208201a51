// Words and numbers for people: stage names, durations, estimates, job errors; a DOM helper.

export const STAGE_NAMES = {
  stage1: "Pose and shape",
  stage2: "Personal shape",
  stage3: "Detail and texture",
  export: "Export",
};

export const STATE_WORDS = {
  queued: "Queued",
  running: "Running",
  succeeded: "Done",
  failed: "Failed",
  cancelled: "Cancelled",
  done: "Done",
};

export const FINAL_STATES = new Set(["succeeded", "failed", "cancelled"]);

/** Seconds as "2.5 s", "45 s", "3 min 05 s" or "1 h 02 min". */
export function duration(seconds) {
  if (seconds == null || !Number.isFinite(seconds)) return "–";
  if (seconds < 10) return `${Math.max(0, seconds).toFixed(1)} s`;
  const s = Math.round(seconds);
  if (s < 60) return `${s} s`;
  if (s < 3600) return `${Math.floor(s / 60)} min ${String(s % 60).padStart(2, "0")} s`;
  return `${Math.floor(s / 3600)} h ${String(Math.floor((s % 3600) / 60)).padStart(2, "0")} min`;
}

const seconds = (from, to) => (new Date(to) - new Date(from)) / 1000;

/** Wall time of the job so far (or in all, once final), seconds. */
export function jobElapsed(job, now = Date.now()) {
  return seconds(job.created_at, job.finished_at ?? now);
}

/** Seconds left in the running stage, from its progress rate; null when unknown. */
export function stageRemaining(stage, now = Date.now()) {
  if (!stage || stage.state !== "running" || !stage.started_at || stage.progress < 0.05) return null;
  const spent = seconds(stage.started_at, now);
  return (spent * (1 - stage.progress)) / stage.progress;
}

/** What went wrong, in plain words, with the server's message kept for detail. */
export function jobProblem(job) {
  if (job.state !== "failed") return null;
  const failed = job.plan.find((s) => job.stages[s]?.state === "failed") ?? job.current_stage;
  const where = failed ? `${STAGE_NAMES[failed] ?? failed} (${failed})` : "Queueing";
  const message = job.error ?? "no reason was recorded";
  let advice = "Retry the job; if it fails again, record the person again.";
  if (/broker|queue/i.test(message)) advice = "The job queue was not reachable. Retry once the service is back.";
  else if (/not implemented/i.test(message)) advice = "This stage is not available on this server yet.";
  else if (/recording|frame|foreground/i.test(message)) advice = "The recording may not show the person well enough; record again.";
  return { headline: `${where} failed.`, advice, message };
}

/** A metric value with its unit for the measurements table (metres to centimetres). */
export function centimetres(metres) {
  return `${(metres * 100).toFixed(1)} cm`;
}

export const words = (name) => name.replaceAll("_", " ").replace(/^./, (c) => c.toUpperCase());

/** A statistic's name in words, its unit suffix (_s, _mm, _m) as a unit: "mean_residual_mm" ->
 *  "Mean residual (mm)". */
export function statName(key) {
  const unit = /_(s|mm|m)$/.exec(key);
  return unit ? `${words(key.slice(0, unit.index))} (${unit[1]})` : words(key);
}

/** Build an element: h("a", {href: "#"}, "text", child). Attributes starting with "on" are listeners. */
export function h(tag, attrs = {}, ...children) {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v == null || v === false) continue;
    if (k.startsWith("on")) el.addEventListener(k.slice(2), v);
    else if (k === "class") el.className = v;
    else el.setAttribute(k, v === true ? "" : v);
  }
  el.append(...children.flat().filter((c) => c != null && c !== false));
  return el;
}
