// Reactions and loads as arrows (three's ArrowHelper). A reaction (the run JSON's node
// `reaction_N`: the support force on a grounded or held node) starts at its node; a point load
// (the IR's case `loads`) ends at its node. One scale for both: the largest force is drawn
// `reach` mm long, and no arrow is shorter than 15% of that (so a small force stays visible).
import * as THREE from "three";

export const REACTION_COLOR = 0xf2f2f2;  // white and magenta: no tension colour (blue to red) is either
export const LOAD_COLOR = 0xff3df0;

// The forces to draw: [{kind: "reaction"|"load", node, force_N}], zero ones left out.
export function forcesOf(ir, solved) {
  const out = [];
  if (!solved) return out;
  for (const n of solved.nodes) {
    if (n.reaction_N && Math.hypot(...n.reaction_N) > 0) out.push({ kind: "reaction", node: n.name, force_N: n.reaction_N });
  }
  const c = ir.cases.find((x) => x.name === solved.name);
  for (const l of c ? c.loads : []) {
    if (Math.hypot(...l.force_N) > 0) out.push({ kind: "load", node: ir.nodes[l.node].name, force_N: l.force_N });
  }
  return out;
}

// mm per N, so that the largest force is `reach` mm long.
export function scaleOf(forces, reach) {
  const max = Math.max(0, ...forces.map((f) => Math.hypot(...f.force_N)));
  return max > 0 ? reach / max : 0;
}

// One ArrowHelper per force, at the node's drawn position `at(name)`, none shorter than floor.
export function arrowObjects(forces, at, mmPerN, floor) {
  return forces.map((f) => {
    const v = new THREE.Vector3(...f.force_N);
    const length = Math.max(floor, v.length() * mmPerN);
    const dir = v.clone().normalize();
    const node = at(f.node);
    const origin = f.kind === "load" ? node.clone().addScaledVector(dir, -length) : node.clone();
    const head = Math.min(4, length * 0.35);
    const arrow = new THREE.ArrowHelper(dir, origin, length, f.kind === "load" ? LOAD_COLOR : REACTION_COLOR, head, head * 0.5);
    arrow.userData.arrow = { ...f, length_mm: length, floor_mm: floor };
    return arrow;
  });
}
