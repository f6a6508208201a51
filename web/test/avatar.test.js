// Unit tests of the avatar panel's warning lines (node --test).
import assert from "node:assert/strict";
import { test } from "node:test";
import { avatarNotes } from "../src/avatar.js";

test("a marginal fit's warning is shown as the avatar resource gives it", () => {
  const warning = "the fit explains the depth only in part: median residual 14.0 mm, 75% of the points explained";
  assert.deepEqual(avatarNotes({ textured: true, warnings: [warning] }), [warning]);
  assert.deepEqual(avatarNotes({ textured: true, warnings: [] }), []);
  assert.deepEqual(avatarNotes({}), []);
});

test("an untextured avatar says so once", () => {
  assert.deepEqual(avatarNotes({ textured: false, warnings: [] }),
    ["This avatar is untextured (its stage makes no texture)."]);
  const noColour = "the recording has no colour: the avatar is untextured";
  assert.deepEqual(avatarNotes({ textured: false, warnings: [noColour] }), [noColour]);
});
