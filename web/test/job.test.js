// Unit tests of which avatar the job page shows (node --test).
import assert from "node:assert/strict";
import { test } from "node:test";
import { publishedStages, shownAvatar } from "../src/job.js";

const FULL = ["stage1", "stage2", "stage3", "export"];
const done = (stats = {}) => ({ state: "done", progress: 1, stats });
const published = done({ avatar: { stage: "x" } });
const job = (fields) => ({ state: "running", plan: FULL, stages: {}, avatar_id: "a1", ...fields });

test("each stage but the plan's last publishes its avatar; the export the last one", () => {
  assert.deepEqual(publishedStages(job({ stages: { stage1: { state: "running", progress: 0.5 } } })), []);
  assert.deepEqual(publishedStages(job({ stages: { stage1: published, stage2: { state: "running" } } })), ["stage1"]);
  assert.deepEqual(publishedStages(job({ stages: { stage1: published, stage2: published, stage3: done(),
    export: done() } })), ["stage1", "stage2", "stage3"]);
  assert.deepEqual(publishedStages(job({ plan: ["stage1", "export"], stages: { stage1: done(), export: done() } })), ["stage1"]);
});

test("the stage-1 preview shows while stage 2 runs, then the finished avatar replaces it", () => {
  assert.equal(shownAvatar(job({ avatar_id: null })).stage, null);
  const preview = shownAvatar(job({ stages: { stage1: published, stage2: { state: "running" } } }));
  assert.equal(preview.stage, "stage1");
  assert.equal(preview.final, false);
  assert.match(preview.note, /preview from Pose and shape \(stage1\)/);
  assert.match(preview.note, /textured, detailed avatar of Detail and texture \(stage3\) replaces it/);
  const finished = shownAvatar(job({ state: "succeeded", stages: { stage1: published, stage2: published,
    stage3: done(), export: done() } }));
  assert.deepEqual([finished.stage, finished.final], ["stage3", true]);
  assert.match(finished.note, /finished avatar, from Detail and texture \(stage3\)/);
  // a job that failed after stage 1 keeps showing its preview, promising nothing more
  const failed = shownAvatar(job({ state: "failed", stages: { stage1: published, stage2: { state: "failed" } } }));
  assert.equal(failed.stage, "stage1");
  assert.doesNotMatch(failed.note, /replaces it/);
});
