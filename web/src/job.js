// The job page: live progress (server-sent events, polling as the fallback), cancel/retry,
// then the avatar: viewer, measurements, stage timings and fit statistics, downloads, and a
// preview of the input recording. The avatar shows as soon as the job publishes one (after
// stage 1 of a longer plan: an untextured preview), and the later stage's replaces it when
// it lands, the viewer saying which it shows.
import { saveBlob } from "./api.js";
import { FINAL_STATES, STAGE_NAMES, STATE_WORDS, centimetres, duration, h, jobProblem,
  statName, words } from "./format.js";
import { warningsPanel } from "./avatar.js";
import { stageBars, timing } from "./jobs.js";

const POLL_MS = [1000, 2000, 4000, 8000, 15000];
const RECONSTRUCTION = ["stage1", "stage2", "stage3"];

/** The stages whose avatar ``job`` has published, oldest first: each stage but the plan's
 *  last publishes its own when done (its statistics note ``avatar``), the export the last
 *  one's. */
export function publishedStages(job) {
  const done = (s) => job.stages?.[s]?.state === "done";
  const planned = (job.plan ?? []).filter((s) => RECONSTRUCTION.includes(s));
  const found = new Set(RECONSTRUCTION.filter((s) => done(s) && job.stages[s].stats?.avatar));
  if (done("export") && planned.length) found.add(planned[planned.length - 1]);
  return RECONSTRUCTION.filter((s) => found.has(s));
}

/** What the viewer shows of ``job``: the best published ``stage`` (null: none yet), whether
 *  it is the job's last (``final``) and the note that says so. */
export function shownAvatar(job) {
  const stages = publishedStages(job);
  if (!job.avatar_id || stages.length === 0) return { stage: null, final: false, note: "" };
  const stage = stages[stages.length - 1];
  const planned = (job.plan ?? []).filter((s) => RECONSTRUCTION.includes(s));
  const last = planned[planned.length - 1] ?? stage;
  const name = (s) => `${STAGE_NAMES[s] ?? s} (${s})`;
  const final = stage === last && job.stages?.export?.state === "done";
  if (final) return { stage, final, note: `The finished avatar, from ${name(stage)}.` };
  const coming = FINAL_STATES.has(job.state) ? "" : ` The ${last === "stage3" ? "textured, detailed" : "later"} avatar of ${name(last)} replaces it when it is done.`;
  return { stage, final, note: `A preview from ${name(stage)}, without the recorded motion.${coming}` };
}

function progressPanel(job, can, act) {
  const problem = jobProblem(job);
  const actions = [];
  if (can.upload && !FINAL_STATES.has(job.state)) {
    actions.push(h("button", { type: "button", id: "cancel", onclick: () => act("cancel") }, "Cancel job"));
  }
  if (can.upload && (job.state === "failed" || job.state === "cancelled")) {
    actions.push(h("button", { type: "button", id: "retry", onclick: () => act("retry") }, "Retry job"));
  }
  return h("section", { class: "panel", "aria-labelledby": "job-title" },
    h("div", { class: "row" },
      h("h1", { id: "job-title" }, `Job ${job.id}`),
      h("span", { class: `badge badge-${job.state}`, id: "job-state", "data-state": job.state },
        STATE_WORDS[job.state]),
      h("div", { class: "actions" }, actions)),
    h("p", { class: "muted" }, `Session ${job.session_id} · started ${new Date(job.created_at).toLocaleString()} · `,
      h("span", { id: "job-time" }, timing(job)),
      job.attempts > 1 ? ` · attempt ${job.attempts}` : ""),
    stageBars(job),
    job.current_stage && job.stages[job.current_stage]?.message
      ? h("p", { class: "muted" }, `${STAGE_NAMES[job.current_stage] ?? job.current_stage}: ${job.stages[job.current_stage].message}`)
      : null,
    problem && h("div", { class: "error", role: "alert" },
      h("p", {}, h("strong", {}, problem.headline), " ", problem.advice),
      h("details", {}, h("summary", {}, "What the server said"), h("p", {}, problem.message))));
}

function viewerPanel() {
  const badge = h("span", { class: "badge", id: "viewer-stage" }, "");
  const canvas = h("canvas", { id: "avatar-canvas", tabindex: "0",
    "aria-label": "3D avatar. Drag or use the arrow keys to move the view, space to play or pause, comma and full stop to step frames." });
  const play = h("button", { type: "button", id: "play", disabled: true, "aria-pressed": "false" }, "Play");
  const scrub = h("input", { type: "range", id: "frame", min: "0", max: "0", value: "0", step: "1", disabled: true });
  const frameLabel = h("output", { id: "frame-label", for: "frame" }, "–");
  const texture = h("input", { type: "checkbox", id: "toggle-texture", checked: true, disabled: true });
  const normal = h("input", { type: "checkbox", id: "toggle-normal", checked: true, disabled: true });
  const coverage = h("input", { type: "checkbox", id: "toggle-coverage", disabled: true });
  const reset = h("button", { type: "button", id: "reset-view" }, "Reset view");
  const note = h("p", { class: "muted", id: "viewer-note", role: "status" }, "Loading the avatar…");
  const section = h("section", { class: "panel viewer", "aria-labelledby": "viewer-title" },
    h("div", { class: "row" }, h("h2", { id: "viewer-title" }, "Avatar"), badge),
    h("div", { class: "canvas-box" }, canvas),
    h("div", { class: "controls" },
      play,
      h("label", { for: "frame", class: "scrub" }, "Frame ", scrub, frameLabel),
      h("label", {}, texture, " Texture"),
      h("label", {}, normal, " Normal map"),
      h("label", { title: "The quality estimate's coverage map: green seen well, yellow seen too little, red never seen." }, coverage, " Coverage"),
      reset),
    note);
  return { section, canvas, play, scrub, frameLabel, texture, normal, coverage, reset, note, badge };
}

/** The viewer in ``ui`` with its controls wired once; ``show(path, shown)`` loads a GLB into
 *  it (replacing the one shown) and says which avatar it is. Null without WebGL. */
async function startViewer(ui) {
  const { AvatarViewer } = await import("./viewer.js");
  let viewer;
  try {
    viewer = new AvatarViewer(ui.canvas, (frame, frames) => {
      ui.scrub.value = String(frame);
      ui.frameLabel.textContent = `${frame + 1} / ${frames}`;
      ui.canvas.dataset.frame = String(frame);
    });
  } catch (err) {  // no WebGL
    ui.note.textContent = `The avatar cannot be shown here: ${err.message}. The downloads still work.`;
    return null;
  }
  const setPlaying = (on) => {
    viewer.play(on);
    ui.play.textContent = on ? "Pause" : "Play";
    ui.play.setAttribute("aria-pressed", String(on));
  };
  ui.play.addEventListener("click", () => setPlaying(!viewer.playing));
  ui.scrub.addEventListener("input", () => {
    setPlaying(false);
    viewer.seek(Number(ui.scrub.value));
  });
  ui.canvas.addEventListener("keydown", (e) => {
    if (viewer.frames < 2) return;
    if (e.key === " ") setPlaying(!viewer.playing);
    else if (e.key === "," || e.key === ".") {
      setPlaying(false);
      viewer.seek(viewer.currentFrame() + (e.key === "," ? -1 : 1));
    } else return;
    e.preventDefault();
  });
  ui.texture.addEventListener("change", () => viewer.setTexture(ui.texture.checked));
  ui.normal.addEventListener("change", () => viewer.setNormalMap(ui.normal.checked));
  ui.coverage.addEventListener("change", () => viewer.showCoverage(ui.coverage.checked));
  ui.reset.addEventListener("click", () => viewer.resetView());
  viewer.show = async (buffer, shown) => {
    setPlaying(false);
    const info = await viewer.load(buffer);
    ui.play.disabled = ui.scrub.disabled = info.frames < 2;
    ui.scrub.max = String(Math.max(info.frames - 1, 0));
    ui.frameLabel.textContent = info.frames > 1 ? `1 / ${info.frames}` : "–";
    ui.texture.checked = ui.normal.checked = true;
    ui.texture.disabled = !info.texture;
    ui.coverage.disabled = !(info.texture && viewer.coverage);  // the map needs the texture's UVs
    ui.coverage.checked = viewer.coverageOn && !ui.coverage.disabled;
    ui.normal.disabled = !info.normalMap;
    const missing = [!info.texture && "texture", !info.normalMap && "normal map"].filter(Boolean);
    ui.note.textContent = `${shown.note} ` + (info.frames > 1 ? `${info.frames} frames of recorded motion.` : "") +
      (missing.length ? ` This avatar has no ${missing.join(" and no ")}${shown.final ? "" : " yet (made by the later stages)"}.` : "");
    ui.badge.textContent = shown.final ? `Final · ${shown.stage}` : `Preview · ${shown.stage}`;
    ui.badge.dataset.stage = shown.stage;
    ui.canvas.dataset.stage = shown.stage;
    ui.canvas.dataset.ready = "true";
  };
  return viewer;
}

/** Load the avatar's coverage map into ``viewer`` and offer its toggle (when the avatar shown
 *  has a texture layout to paint it in). */
function showCoverageIn(viewer, ui, api, avatarId) {
  api.blob(`/v1/avatars/${avatarId}/coverage.png`).then(async (blob) => {
    await viewer.setCoverage(blob);
    ui.coverage.disabled = ui.texture.disabled;
  }, () => { ui.coverage.disabled = true; });
}

function measurementsPanel(measurements) {
  const rows = Object.entries(measurements ?? {});
  return h("section", { class: "panel", "aria-labelledby": "measure-title" },
    h("h2", { id: "measure-title" }, "Measurements"),
    rows.length === 0 ? h("p", { class: "muted" }, "No measurements.")
      : h("table", { id: "measurements" },
        h("thead", {}, h("tr", {}, h("th", { scope: "col" }, "Measure"), h("th", { scope: "col" }, "Value"))),
        h("tbody", {}, rows.map(([k, v]) => h("tr", {}, h("th", { scope: "row" }, words(k)),
          h("td", {}, typeof v === "number" ? centimetres(v) : String(v)))))));
}

function qualityPanel(api, avatarId, quality) {
  const rows = Object.entries(quality.measurements ?? {});
  const img = h("img", { id: "coverage-map", alt: "The coverage map in the avatar's texture layout: green seen well, yellow seen too little, red never seen." });
  api.blob(`/v1/avatars/${avatarId}/coverage.png`).then((blob) => { img.src = URL.createObjectURL(blob); }, () => img.remove());
  return h("section", { class: "panel", "aria-labelledby": "quality-title" },
    h("h2", { id: "quality-title" }, "How far to trust it"),
    quality.rescan_advised
      ? h("div", { id: "rescan", role: "status" }, h("p", {}, h("strong", {}, "A new recording is advised:")),
        h("ul", {}, (quality.reasons ?? []).map((r) => h("li", {}, r))))
      : h("p", { id: "rescan" }, "No need to record again."),
    h("table", { id: "expected-errors" },
      h("thead", {}, h("tr", {}, h("th", { scope: "col" }, "Measure"), h("th", { scope: "col" }, "± (9 in 10)"),
        h("th", { scope: "col" }, "Seen"))),
      h("tbody", {}, rows.map(([k, e]) => h("tr", {}, h("th", { scope: "row" }, words(k)),
        h("td", {}, `${(e.interval_90_mm[1] / 10).toFixed(1)} cm`),
        h("td", {}, `${Math.round(100 * e.coverage)} %`))))),
    img);
}

const SCALAR = (v) => typeof v === "number" || typeof v === "string" || typeof v === "boolean";
const cell = (v) => (typeof v === "number" ? (Number.isInteger(v) ? String(v) : v.toFixed(3)) : String(v));

function statsPanel(job) {
  const blocks = job.plan.filter((s) => job.stages[s]).map((name) => {
    const stage = job.stages[name];
    const stats = stage.stats ?? {};
    const rows = [["Wall time", duration(stage.seconds)]];
    for (const [k, v] of Object.entries(stats)) {
      if (k === "measurements" || k === "fits" || k === "timings") continue;
      if (k.endsWith("_bytes") && typeof v === "number") rows.push([`${words(k.slice(0, -6))} size`, `${(v / 1e6).toFixed(2)} MB`]);
      else if (SCALAR(v)) rows.push([statName(k), cell(v)]);
      else if (Array.isArray(v) && v.every(SCALAR)) rows.push([statName(k), v.length ? v.join(", ") : "none"]);
    }
    for (const [k, v] of Object.entries(stats.timings ?? {})) {
      rows.push([`Time: ${words(k.replace(/_s$/, ""))}`, duration(v)]);
    }
    const fits = Array.isArray(stats.fits) ? stats.fits : [];
    const cols = fits.length ? Object.keys(fits[0]) : [];
    return h("div", { class: "stage-stats", "data-stage": name },
      h("h3", {}, STAGE_NAMES[name] ? `${STAGE_NAMES[name]}${name.startsWith("stage") ? ` (${name})` : ""}` : name),
      h("table", {}, h("tbody", {}, rows.map(([k, v]) => h("tr", {}, h("th", { scope: "row" }, k), h("td", {}, v))))),
      fits.length ? h("details", {}, h("summary", {}, `Per-frame fit (${fits.length} frames)`),
        h("div", { class: "scroll" }, h("table", {},
          h("thead", {}, h("tr", {}, cols.map((c) => h("th", { scope: "col" }, statName(c))))),
          h("tbody", {}, fits.map((f) => h("tr", {}, cols.map((c) => h("td", {}, cell(f[c])))))))))
        : null);
  });
  return h("section", { class: "panel", "aria-labelledby": "stats-title" },
    h("h2", { id: "stats-title" }, "Stage timings and fit statistics"), blocks);
}

function downloadsPanel(api, avatarId, frames) {
  const status = h("p", { class: "muted", role: "status", id: "download-status" });
  const fmt = h("select", { id: "dl-format" },
    h("option", { value: "glb" }, "GLB (rigged)"), h("option", { value: "obj.zip" }, "OBJ (zip)"),
    h("option", { value: "ply" }, "PLY (points and colours)"));
  const lod = h("select", { id: "dl-lod" }, h("option", { value: "1" }, "Fine"), h("option", { value: "2" }, "Coarse"));
  const size = h("select", { id: "dl-texture" }, h("option", { value: "" }, "As fitted"),
    ["512", "1024", "2048"].map((s) => h("option", { value: s }, `${s} px`)));
  const pose = h("select", { id: "dl-pose" }, h("option", { value: "" }, "A-pose"),
    h("option", { value: "t-pose" }, "T-pose"),
    Array.from({ length: frames }, (_, k) => h("option", { value: String(k) }, `Frame ${k + 1}`)));
  const anim = h("input", { type: "checkbox", id: "dl-animation" });
  const sync = () => {
    anim.disabled = fmt.value !== "glb" || pose.value !== "";
    if (anim.disabled) anim.checked = false;
  };
  fmt.addEventListener("change", sync);
  pose.addEventListener("change", sync);
  async function fetchFile(path, filename) {
    status.textContent = `Preparing ${filename}…`;
    try {
      saveBlob(await api.blob(path), filename);
      status.textContent = `Downloaded ${filename}.`;
    } catch (err) {
      status.textContent = err.message;
    }
  }
  const form = h("form", { id: "download-form", onsubmit: (e) => {
    e.preventDefault();
    const q = new URLSearchParams();
    if (lod.value !== "1") q.set("lod", lod.value);
    if (size.value) q.set("texture_size", size.value);
    if (pose.value) q.set("pose", pose.value);
    if (anim.checked) q.set("animation", "true");
    const query = q.toString();
    fetchFile(`/v1/avatars/${avatarId}.${fmt.value}${query ? `?${query}` : ""}`, `avatar-${avatarId}.${fmt.value}`);
  } },
  h("label", {}, "Format ", fmt), h("label", {}, "Detail ", lod), h("label", {}, "Texture ", size),
  h("label", {}, "Pose ", pose), h("label", {}, anim, " Recorded motion"),
  h("button", { type: "submit", id: "download" }, "Download"));
  sync();
  return h("section", { class: "panel", "aria-labelledby": "dl-title" },
    h("h2", { id: "dl-title" }, "Downloads"), form,
    h("p", {},
      h("button", { type: "button", class: "link", id: "dl-measurements",
        onclick: () => fetchFile(`/v1/avatars/${avatarId}/measurements`, `measurements-${avatarId}.json`) }, "Measurements (JSON)"),
      " · ",
      h("button", { type: "button", class: "link", id: "dl-poses",
        onclick: () => fetchFile(`/v1/avatars/${avatarId}/poses`, `poses-${avatarId}.json`) }, "Poses (JSON)")),
    status);
}

function previewPanel(api, sessionId) {
  const img = h("img", { id: "preview", alt: "Evenly spaced frames of the recording: colour-mapped depth (near blue, far yellow) beside colour." });
  const note = h("p", { class: "muted" }, "Loading the recording preview…");
  api.blob(`/v1/sessions/${sessionId}/preview.jpg?frames=4`).then((blob) => {
    img.src = URL.createObjectURL(blob);
    note.textContent = "Depth (near blue, far yellow, black: no measurement) beside colour, for evenly spaced frames.";
  }, (err) => {
    note.textContent = err.message;
  });
  return h("section", { class: "panel", "aria-labelledby": "preview-title" },
    h("h2", { id: "preview-title" }, "Recording"), img, note);
}

export function jobView(api, root, jobId, can, announce) {
  let stopped = false;
  let timer = null;
  let viewer = null;
  let viewerUi = null;
  let shownStage = null;  // the stage whose avatar the page shows, and whether it is the last
  let shownFinal = false;
  let loads = 0;  // the latest avatar asked for: an older one that arrives late is dropped
  const top = h("div", { id: "job-progress" });
  const results = h("div", { class: "results" });
  const banner = h("p", { class: "error", role: "alert", hidden: true });
  root.replaceChildren(h("p", {}, h("a", { href: "#/jobs" }, "← All jobs")), banner, top, results);
  let job = null;

  async function act(what) {
    try {
      show(await api.post(`/v1/jobs/${jobId}/${what}`));
      announce(what === "cancel" ? "Job cancelled" : "Job queued again");
      if (what === "retry") follow();
    } catch (err) {
      banner.textContent = err.message;
      banner.hidden = false;
    }
  }

  function show(next) {
    const changed = !job || job.state !== next.state;
    job = next;
    const focused = document.activeElement?.id;
    top.replaceChildren(progressPanel(job, can, act));
    if (focused) document.getElementById(focused)?.focus();
    if (changed) announce(`Job ${STATE_WORDS[job.state].toLowerCase()}`);
    const shown = shownAvatar(job);
    if (shown.stage && (shown.stage !== shownStage || (shown.final && !shownFinal))) {
      shownStage = shown.stage;
      shownFinal = shown.final;
      if (!shown.final) announce(`A preview of the avatar (${shown.stage}) is ready`);
      showResults(shown);
    }
  }

  async function showResults(shown) {
    const token = ++loads;
    const panels = [];
    if (can.read && !viewerUi) viewerUi = viewerPanel();
    if (viewerUi) panels.push(viewerUi.section);
    const side = h("div", { class: "side" });
    panels.push(side);
    results.replaceChildren(...panels);
    const frames = job.stages.stage1?.stats?.frames_used ?? 0;
    if (can.read) {
      if (!viewer) viewer = await startViewer(viewerUi);
      // a preview is the stage's own GLB (no worker needed); the finished one has its motion
      const query = shown.final ? `animation=true&stage=${shown.stage}` : `stage=${shown.stage}`;
      if (viewer) {
        api.arrayBuffer(`/v1/avatars/${job.avatar_id}.glb?${query}`).then(async (buffer) => {
          if (token === loads && !stopped) await viewer.show(buffer, shown);
        }).catch((err) => {  // the GLB could not be made or read
          if (token === loads) viewerUi.note.textContent = `The avatar cannot be shown here: ${err.message}. The downloads still work.`;
        });
      }
      try {
        const avatar = await api.json(`/v1/avatars/${job.avatar_id}`);
        side.append(...[warningsPanel(avatar)].filter(Boolean), measurementsPanel(avatar.measurements));
        if (avatar.quality) {
          side.append(qualityPanel(api, job.avatar_id, avatar.quality));
          if (viewer) showCoverageIn(viewer, viewerUi, api, job.avatar_id);
        }
      } catch (err) {
        side.append(h("p", { class: "error" }, err.message));
      }
      side.append(downloadsPanel(api, job.avatar_id, frames));
    }
    side.append(statsPanel(job), previewPanel(api, job.session_id));
    if (stopped) viewer?.dispose();
  }

  async function poll(k = 0) {
    if (stopped) return;
    try {
      show(await api.json(`/v1/jobs/${jobId}`));
      banner.hidden = true;
      k = 0;
    } catch (err) {
      banner.textContent = err.message;
      banner.hidden = false;
      k += 1;
    }
    if (!FINAL_STATES.has(job?.state)) timer = setTimeout(() => poll(k), POLL_MS[Math.min(k, POLL_MS.length - 1)]);
  }

  const abort = new AbortController();
  async function follow() {
    try {
      await api.events(`/v1/jobs/${jobId}/events`, (name, data) => {
        if (name === "job") show(data);
      }, abort.signal);
    } catch (err) {
      if (err.name === "AbortError") return;
    }
    if (!stopped && !FINAL_STATES.has(job?.state)) poll(1);  // the stream broke: poll instead
  }

  api.json(`/v1/jobs/${jobId}`).then((first) => {
    show(first);
    if (!FINAL_STATES.has(first.state)) follow();
  }, (err) => {
    banner.textContent = err.message;
    banner.hidden = false;
  });
  const tick = setInterval(() => {
    const el = document.getElementById("job-time");
    if (el && job) el.textContent = timing(job);
  }, 1000);

  return () => {
    stopped = true;
    abort.abort();
    clearTimeout(timer);
    clearInterval(tick);
    viewer?.dispose();
  };
}
