// Unit tests of the dashboard's words and numbers (node --test).
import assert from "node:assert/strict";
import { test } from "node:test";
import { Api, plainHttpError } from "../src/api.js";
import { duration, jobProblem, stageRemaining, statName } from "../src/format.js";

const job = (fields) => ({ state: "running", plan: ["stage1", "export"], stages: {},
  current_stage: null, error: null, ...fields });

test("durations read as people say them", () => {
  assert.equal(duration(0.27), "0.3 s");
  assert.equal(duration(45), "45 s");
  assert.equal(duration(185), "3 min 05 s");
  assert.equal(duration(3725), "1 h 02 min");
  assert.equal(duration(null), "–");
});

test("the estimate extrapolates the running stage's progress", () => {
  const started = new Date(0).toISOString();
  const stage = { state: "running", progress: 0.25, started_at: started };
  assert.equal(stageRemaining(stage, 30_000), 90);
  assert.equal(stageRemaining({ ...stage, progress: 0.01 }, 30_000), null);  // too early to say
  assert.equal(stageRemaining({ ...stage, state: "done" }, 30_000), null);
});

test("a failed job names its stage and what to do", () => {
  assert.equal(jobProblem(job({})), null);
  const failed = jobProblem(job({ state: "failed", current_stage: "stage1", error: "too few foreground points in every frame",
    stages: { stage1: { state: "failed", progress: 0.1 } } }));
  assert.equal(failed.headline, "Pose and shape (stage1) failed.");
  assert.match(failed.advice, /record again/);
  assert.equal(failed.message, "too few foreground points in every frame");
  const queue = jobProblem(job({ state: "failed", error: "could not queue the job, broker unreachable: refused" }));
  assert.equal(queue.headline, "Queueing failed.");
  assert.match(queue.advice, /Retry once the service is back/);
});

test("HTTP errors become sentences", () => {
  assert.match(plainHttpError(401, "unknown or revoked API key"), /not accepted/);
  assert.equal(plainHttpError(404, "no job 'x'"), "Not found: no job 'x'.");
  assert.match(plainHttpError(0, "TypeError"), /cannot be reached/);
  assert.match(plainHttpError(503, "broker down"), /server had a problem \(broker down\)/);
});

test("statistic names carry their units", () => {
  assert.equal(statName("mean_residual_mm"), "Mean residual (mm)");
  assert.equal(statName("load_s"), "Load (s)");
  assert.equal(statName("frames_used"), "Frames used");
});

test("a file still being made (202) is asked for again after its Retry-After", async () => {
  const answers = [[202, { "Retry-After": "3" }], [202, {}], [200, {}]];
  const asked = [];
  globalThis.fetch = async (path) => {
    asked.push(path);
    const [status, headers] = answers.shift();
    return new Response(status === 200 ? "glTF" : null, { status, headers });
  };
  const waits = [];
  const api = new Api("key");
  const body = await api.file("/v1/avatars/a.glb?animation=true", {
    sleep: async (s) => waits.push(s) });
  assert.equal(await body.text(), "glTF");
  assert.deepEqual(waits, [3, 2]);
  assert.equal(asked.length, 3);
  answers.push([202, {}]);
  await assert.rejects(api.file("/x", { maxWaitS: 0, sleep: async () => {} }),
                       /still being made/);
});
