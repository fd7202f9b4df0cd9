// The hpn run viewer: reads the run document from #hpn-data (docs/viewer.md)
// and draws it. Time t runs from 0 (the start state) to N (after the N
// executed steps); during [k, k+1) step k runs, its motions sharing the
// step's time. Every frame is drawn from the document alone, so scrubbing
// and playing show the same thing.
(function () {
  "use strict";
  const doc = JSON.parse(document.getElementById("hpn-data").textContent);
  const steps = doc.steps || [];
  const frames = doc.frames || [];
  const scene = doc.scene;
  const N = steps.length;
  const SVGNS = "http://www.w3.org/2000/svg";
  const $ = (id) => document.getElementById(id);

  // ---- small helpers ----
  function el(tag, attrs, parent, text) {
    const e = tag.startsWith("svg:") ? document.createElementNS(SVGNS, tag.slice(4)) : document.createElement(tag);
    for (const k in attrs || {}) e.setAttribute(k, attrs[k]);
    if (text !== undefined) e.textContent = text;
    if (parent) parent.appendChild(e);
    return e;
  }
  // World coordinates have y up; the SVG's y goes down.
  function ptsAttr(flat) {
    let s = "";
    for (let i = 0; i + 1 < flat.length; i += 2) s += flat[i] + "," + -flat[i + 1] + " ";
    return s;
  }
  function ringsPath(rings) {
    let d = "";
    for (const r of rings || []) {
      if (r.length < 6) continue;
      d += "M" + r[0] + "," + -r[1];
      for (let i = 2; i + 1 < r.length; i += 2) d += "L" + r[i] + "," + -r[i + 1];
      d += "Z";
    }
    return d;
  }
  function compose(a, b) {  // pose a ∘ b, poses as [x, y, theta]
    const c = Math.cos(a[2]), s = Math.sin(a[2]);
    return [a[0] + c * b[0] - s * b[1], a[1] + s * b[0] + c * b[1], a[2] + b[2]];
  }
  function transformAttr(p) {
    return "translate(" + p[0] + "," + -p[1] + ") rotate(" + (-p[2] * 180 / Math.PI) + ")";
  }
  // The pose a fraction u of the way along a path, by length.
  function along(poses, u) {
    if (poses.length === 0) return null;
    if (poses.length === 1 || u <= 0) return poses[0];
    const lens = [0];
    for (let i = 1; i < poses.length; i++) {
      lens.push(lens[i - 1] + Math.hypot(poses[i][0] - poses[i - 1][0], poses[i][1] - poses[i - 1][1]) + 0.2 * Math.abs(poses[i][2] - poses[i - 1][2]));
    }
    const total = lens[lens.length - 1];
    if (u >= 1 || total === 0) return poses[poses.length - 1];
    const want = u * total;
    let i = 1;
    while (i < lens.length - 1 && lens[i] < want) i++;
    const seg = lens[i] - lens[i - 1], f = seg > 0 ? (want - lens[i - 1]) / seg : 1;
    const a = poses[i - 1], b = poses[i];
    return [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])];
  }

  // ---- header, statistics, explanation ----
  const status = $("status");
  status.textContent = doc.status;
  status.className = "badge " + doc.status;
  const stats = $("stats");
  const statRows = Object.assign({}, doc.stats || {});
  if (doc.final) statRows["goal holds"] = doc.final.holds;
  statRows["executed steps"] = N;
  for (const k in statRows) {
    const tr = el("tr", {}, stats);
    el("td", {}, tr, k);
    el("td", {}, tr, String(statRows[k]));
  }
  if (doc.explanation) {
    $("explanation").hidden = false;
    $("explanation").textContent = doc.explanation;
  }

  // ---- the world ----
  const svg = $("world");
  const bodyEls = [];
  let robotEl = null, robotLabel = null, sweptEl = null, namedEl = null, pathEl = null, beliefEl = null;
  if (!scene) {
    svg.classList.add("none");
    document.body.classList.add("symbolic");
  } else {
    let minx = Infinity, miny = Infinity, maxx = -Infinity, maxy = -Infinity;
    for (const r of scene.workspace) for (let i = 0; i + 1 < r.length; i += 2) {
      minx = Math.min(minx, r[i]); maxx = Math.max(maxx, r[i]);
      miny = Math.min(miny, r[i + 1]); maxy = Math.max(maxy, r[i + 1]);
    }
    if (!isFinite(minx)) { minx = -1; miny = -1; maxx = 1; maxy = 1; }
    const pad = 0.3;
    svg.setAttribute("viewBox", [minx - pad, -maxy - pad, maxx - minx + 2 * pad, maxy - miny + 2 * pad].join(" "));
    svg.setAttribute("preserveAspectRatio", "xMidYMid meet");
    el("svg:path", {d: ringsPath(scene.workspace), fill: "#fafafa", stroke: "#222", "stroke-width": 0.03, "fill-rule": "evenodd"}, svg);
    const colours = ["#ffd166", "#06d6a0", "#118ab2", "#ef476f", "#8338ec", "#fb8500"];
    scene.regions.forEach((r, i) => {
      const c = colours[i % colours.length];
      el("svg:polygon", {points: ptsAttr(r.points), fill: c, "fill-opacity": 0.3, stroke: c, "stroke-width": 0.02, class: "region"}, svg);
      let x = 0, y = -Infinity;
      for (let k = 0; k + 1 < r.points.length; k += 2) { x += r.points[k]; y = Math.max(y, r.points[k + 1]); }
      x /= Math.max(1, r.points.length / 2);
      el("svg:text", {x: x, y: -(y - 0.12), "text-anchor": "middle", fill: "#333"}, svg, r.name);
    });
    el("svg:path", {d: ringsPath(scene.obstacles), fill: "#555", stroke: "#333", "stroke-width": 0.01, "fill-rule": "evenodd"}, svg);
    // A partially observed run (docs/belief.md): the belief drawn under the
    // true bodies, each mode a faded footprint (the likelier, the less
    // faded) with a dashed circle of two deviations for a spread one.
    beliefEl = el("svg:g", {class: "belief"}, svg);
    sweptEl = el("svg:path", {fill: "#f4a261", "fill-opacity": 0.3, stroke: "none", "fill-rule": "nonzero", class: "swept"}, svg);
    namedEl = el("svg:path", {fill: "none", stroke: "#6a4c93", "stroke-width": 0.025, "stroke-dasharray": "0.06 0.04", class: "named"}, svg);
    pathEl = el("svg:polyline", {fill: "none", stroke: "#264653", "stroke-width": 0.02, "stroke-opacity": 0.8, class: "path"}, svg);
    scene.bodies.forEach((b, i) => {
      if (!b.present) { bodyEls.push(null); return; }
      const g = el("svg:g", {class: "body", "data-name": b.name}, svg);
      el("svg:polygon", {points: ptsAttr(b.shape), fill: "#8ecae6", stroke: "#023047", "stroke-width": 0.02}, g);
      const label = el("svg:text", {x: 0, y: 0.05, "text-anchor": "middle", fill: "#023047"}, g, b.name);
      bodyEls.push({g: g, label: label});
    });
    robotEl = el("svg:g", {class: "robot"}, svg);
    el("svg:polygon", {points: ptsAttr(scene.robot.shape), fill: "#d62828", "fill-opacity": 0.15, stroke: "#d62828", "stroke-width": 0.03}, robotEl);
    robotLabel = el("svg:text", {x: 0, y: 0.05, "text-anchor": "middle", fill: "#d62828"}, robotEl, "robot");
  }

  // Bodies after k steps, [x, y, theta, held] each: the frames list only the
  // bodies that changed, so the states are built once here.
  const states = [];
  if (scene) {
    states.push(scene.bodies.map((b) => b.pose.concat([b.held])));
    for (const f of frames) {
      const next = states[states.length - 1].slice();
      for (const m of f.moved || []) next[m[0]] = m.slice(1);
      states.push(next);
    }
  }
  function bodiesAfter(k) {
    return states[Math.max(0, Math.min(k, states.length - 1))];
  }

  // The scene at time t: robot pose, each body's pose, the step's highlights.
  function sceneAt(t) {
    const home = scene.robot.home;
    if (N === 0 || t >= N) {
      const bodies = bodiesAfter(N).map((b, i) => (b[3] ? compose(home, scene.bodies[i].carry) : b));
      return {robot: home, bodies: bodies, step: -1};
    }
    const k = Math.floor(t), u = t - k;
    const before = bodiesAfter(k), after = bodiesAfter(k + 1);
    const motions = (frames[k] && frames[k].motions) || [];
    let robot = home, j = -1;
    if (motions.length) {
      j = Math.min(motions.length - 1, Math.floor(u * motions.length));
      robot = along(motions[j].poses, u * motions.length - j) || home;
    }
    const bodies = before.map((b, i) => {
      if (j >= 0 && motions[j].carried === i) return compose(robot, scene.bodies[i].carry);
      let putDown = false;
      for (let m = 0; m < j; m++) if (motions[m].carried === i) putDown = true;
      const st = putDown ? after[i] : b;
      if (st[3]) return compose(robot, scene.bodies[i].carry);
      return st;
    });
    return {robot: robot, bodies: bodies, step: k};
  }

  let highlighted = -2;
  // The belief before step k (after k - 1 steps): the scene's, then each frame's.
  function beliefBefore(k) {
    for (let j = Math.min(k, frames.length) - 1; j >= 0; j--) if (frames[j].belief) return frames[j].belief;
    return scene.belief || [];
  }
  function drawBelief(k) {
    if (!beliefEl) return;
    while (beliefEl.firstChild) beliefEl.removeChild(beliefEl.firstChild);
    for (const [i, modes] of beliefBefore(k)) {
      const b = scene.bodies[i];
      for (const [x, y, sigma, w] of modes) {
        const g = el("svg:g", {class: "mode", "data-name": b.name, transform: transformAttr([x, y, b.pose[2]])}, beliefEl);
        el("svg:polygon", {points: ptsAttr(b.shape), fill: "#8ecae6", "fill-opacity": 0.1 + 0.5 * w / 1000,
                           stroke: "#023047", "stroke-width": 0.012, "stroke-dasharray": "0.04 0.03"}, g);
        if (sigma > 0) el("svg:circle", {cx: 0, cy: 0, r: 2 * sigma, fill: "none", stroke: "#023047",
                                         "stroke-width": 0.01, "stroke-dasharray": "0.03 0.02"}, g);
      }
    }
  }
  function drawWorld(t) {
    if (!scene) return;
    const s = sceneAt(t);
    robotEl.setAttribute("transform", transformAttr(s.robot));
    robotLabel.setAttribute("transform", "rotate(" + (s.robot[2] * 180 / Math.PI) + ")");
    s.bodies.forEach((p, i) => {
      const e = bodyEls[i];
      if (!e) return;
      e.g.setAttribute("transform", transformAttr(p));
      e.label.setAttribute("transform", "rotate(" + (p[2] * 180 / Math.PI) + ")");
    });
    if (s.step !== highlighted) {
      highlighted = s.step;
      drawBelief(s.step < 0 ? N : s.step);
      const f = s.step >= 0 ? frames[s.step] || {} : {};
      let swept = "", pts = "";
      for (const m of f.motions || []) {
        swept += ringsPath(m.swept);
        for (const p of m.poses) pts += p[0] + "," + -p[1] + " ";
      }
      sweptEl.setAttribute("d", swept);
      pathEl.setAttribute("points", pts);
      let named = "";
      for (const r of f.regions || []) named += ringsPath(r);
      namedEl.setAttribute("d", named);
    }
  }

  // ---- the state's literals ----
  const literalsEl = $("literals");
  let shownState = -1;
  function drawLiterals(k) {
    if (k === shownState) return;
    shownState = k;
    const state = new Set(doc.initial || []);
    for (let i = 0; i < k && i < frames.length; i++) {
      for (const l of frames[i].removed || []) state.delete(l);
      for (const l of frames[i].added || []) state.add(l);
    }
    const last = k > 0 ? frames[k - 1] : null;
    const added = new Set(last ? last.added : []);
    literalsEl.textContent = "";
    for (const l of Array.from(state).sort()) el("li", {class: added.has(l) ? "added" : ""}, literalsEl, l);
    if (last) for (const l of last.removed || []) el("li", {class: "removed"}, literalsEl, l);
    $("state-note").textContent = k === 0 ? "at the start" : "after step " + k + (last && (last.added.length || last.removed.length) ? " (changes marked)" : "");
  }

  // ---- steps and timeline ----
  const stepsEl = $("steps"), timeline = $("timeline");
  const stepItems = [], cells = [];
  steps.forEach((s, i) => {
    const slipped = frames[i] && frames[i].slip !== undefined;
    const cls = (s.ok ? "" : "failed") + (slipped ? " slipped" : "");
    const li = el("li", {class: cls, "data-step": i}, stepsEl, s.text);
    li.title = "operator " + s.operator + ", depth " + s.depth + (slipped ? ", slipped " + frames[i].slip + " m" : "");
    li.addEventListener("click", () => { pause(); setTime(i + 1); });
    stepItems.push(li);
    const c = el("div", {class: "cell " + cls, title: (i + 1) + ". " + s.text, "data-step": i}, timeline);
    c.addEventListener("click", () => { pause(); setTime(i + 1); });
    cells.push(c);
  });

  // ---- the tree ----
  const nodes = [];      // by id
  const deepest = [];    // step -> deepest node id that made it
  function buildNode(n, parent) {
    const div = el("div", {class: "node", "data-node": n.id}, parent);
    const head = el("div", {class: "head"}, div);
    const toggle = el("span", {class: "toggle"}, head, n.children.length || n.plan.length ? "▾" : "·");
    el("span", {}, head, "{" + n.goal.join(", ") + "}");
    const outcome = n.outcome || "pending";
    el("span", {class: "outcome " + outcome.replace(/ /g, "-")}, head, "→ " + outcome);
    const body = el("div", {class: "body"}, div);
    if (n.levels.length) el("div", {class: "levels"}, body, "levels: " + n.levels.map((l) => l[0] + " " + l[1]).join(", "));
    const meta = [];
    if (n.plans) meta.push(n.plans + " PLAN call" + (n.plans === 1 ? "" : "s"));
    if (n.end > n.first) meta.push("steps " + (n.first + 1) + "–" + n.end);
    if (n.peephole) meta.push("peephole: " + n.peephole);
    if (meta.length) el("div", {class: "meta"}, body, meta.join(" · "));
    if (n.plan.length) {
      const ol = el("ol", {class: "plan"}, body);
      for (const p of n.plan) el("li", {class: p.abstract ? "abstract" : ""}, ol, p.text);
    }
    nodes[n.id] = {n: n, div: div};
    for (let s = n.first; s < n.end; s++) deepest[s] = n.id;
    toggle.addEventListener("click", (ev) => { ev.stopPropagation(); div.classList.toggle("collapsed"); });
    head.addEventListener("click", () => selectNode(n.id));
    for (const c of n.children) buildNode(c, body);
    if (n.depth >= 3 && n.children.length) div.classList.add("collapsed");
  }
  if (doc.tree) buildNode(doc.tree, $("tree"));
  else el("p", {}, $("tree"), doc.status === "world" ? "No run: the world alone." : "No tree.");

  let selected = -1;
  function selectNode(id) {
    if (selected >= 0) nodes[selected].div.classList.remove("selected");
    stepItems.forEach((li) => li.classList.remove("selected"));
    cells.forEach((c) => c.classList.remove("selected"));
    if (id === selected) { selected = -1; return; }
    selected = id;
    const n = nodes[id].n;
    nodes[id].div.classList.add("selected");
    for (let s = n.first; s < n.end; s++) {
      stepItems[s].classList.add("selected");
      cells[s].classList.add("selected");
    }
    if (n.end > n.first) { pause(); setTime(n.first); }
  }

  // ---- time ----
  const scrub = $("scrub"), clock = $("clock"), playBtn = $("play");
  scrub.max = String(N);
  let t = 0, playing = false, lastTick = 0, currentStep = -2, currentNode = -1;
  function setTime(v) {
    t = Math.max(0, Math.min(N, v));
    scrub.value = String(t);
    drawWorld(t);
    const k = Math.floor(t + 1e-9);
    drawLiterals(Math.min(k, N));
    const running = t < N && N > 0 ? Math.floor(t) : -1;
    clock.textContent = (running >= 0 ? "step " + (running + 1) : N ? "end" : "no steps") + " · " + Math.min(k, N) + "/" + N + " done";
    const cur = running >= 0 ? running : (N ? N - 1 : -1);
    if (cur !== currentStep) {
      if (currentStep >= 0) { stepItems[currentStep].classList.remove("current"); cells[currentStep].classList.remove("current"); }
      currentStep = cur;
      if (cur >= 0) {
        stepItems[cur].classList.add("current");
        cells[cur].classList.add("current");
        if (playing) stepItems[cur].scrollIntoView({block: "nearest"});
      }
      const nid = cur >= 0 && deepest[cur] !== undefined ? deepest[cur] : -1;
      if (nid !== currentNode) {
        if (currentNode >= 0) nodes[currentNode].div.classList.remove("current");
        currentNode = nid;
        if (nid >= 0) nodes[nid].div.classList.add("current");
      }
    }
    document.body.dataset.time = String(t);
    document.body.dataset.atEnd = String(t >= N);
  }
  function tick(now) {
    if (!playing) return;
    const dt = lastTick ? (now - lastTick) / 1000 : 0;
    lastTick = now;
    setTime(t + dt * parseFloat($("speed").value));
    if (t >= N) { pause(); return; }
    requestAnimationFrame(tick);
  }
  function play() {
    if (N === 0) return;
    if (t >= N) setTime(0);
    playing = true;
    lastTick = 0;
    playBtn.innerHTML = "&#10073;&#10073; Pause";
    requestAnimationFrame(tick);
  }
  function pause() {
    playing = false;
    playBtn.innerHTML = "&#9654; Play";
  }
  playBtn.addEventListener("click", () => (playing ? pause() : play()));
  $("next").addEventListener("click", () => { pause(); setTime(Math.floor(t + 1e-9) + 1); });
  $("prev").addEventListener("click", () => { pause(); setTime(Math.ceil(t - 1e-9) - 1); });
  scrub.addEventListener("input", () => { pause(); setTime(parseFloat(scrub.value)); });
  document.addEventListener("keydown", (e) => {
    if (e.target.tagName === "INPUT" || e.target.tagName === "SELECT") return;
    if (e.key === " ") { e.preventDefault(); playing ? pause() : play(); }
    else if (e.key === "ArrowRight") $("next").click();
    else if (e.key === "ArrowLeft") $("prev").click();
  });

  // For tests and scripts: the run's counts and the bodies drawn now.
  window.hpnViewer = {
    steps: N,
    nodes: () => nodes.length,
    setTime: setTime,
    time: () => t,
    play: play,
    bodies: () => (scene ? sceneAt(t).bodies.map((p, i) => ({name: scene.bodies[i].name, x: p[0], y: p[1], theta: p[2]})) : []),
  };
  setTime(0);
})();
