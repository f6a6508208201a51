// What to know before trusting an avatar: its warnings (a marginal fit, other people in view,
// no usable background shot, ...) and whether it is textured, as the avatar resource says them.
import { h } from "./format.js";

/** The lines to show for an avatar resource: its warnings, then a note when it is untextured
 *  (said once: the untextured warning of a recording without colour already tells it). */
export function avatarNotes(avatar) {
  const notes = [...(avatar?.warnings ?? [])];
  if (avatar?.textured === false && !notes.some((n) => n.includes("untextured"))) {
    notes.push("This avatar is untextured (its stage makes no texture).");
  }
  return notes;
}

/** The avatar panel's warning lines; null when there is nothing to say. */
export function warningsPanel(avatar) {
  const notes = avatarNotes(avatar);
  if (notes.length === 0) return null;
  return h("section", { class: "panel warning", id: "avatar-warnings", role: "status",
    "aria-labelledby": "warnings-title" },
    h("h2", { id: "warnings-title" }, "Before you trust it"),
    h("ul", {}, notes.map((n) => h("li", { class: "warning-line" }, n))));
}
