// romap view: draw a labelled segment map, edit true labels, save them back to the server.
"use strict";
(function () {
  const COLORS = { W: "#222222", D: "#d32f2f", O: "#2e7d32" };
  const NONE = "#9e9e9e";
  const token = document.querySelector('meta[name="romap-token"]').content;
  const canvas = document.getElementById("map");
  const ctx = canvas.getContext("2d");
  const tip = document.getElementById("tip");
  const statusEl = document.getElementById("status");

  const state = {
    doc: null, truth: {}, saved: {}, selected: new Set(), undo: [], redo: [],
    view: { scale: 1, ox: 0, oy: 0 }, hover: null, drag: null, box: null, saving: false,
  };
  const api = { state: state, ready: false };
  window.romap = api;

  function setStatus(text, kind) {
    statusEl.textContent = text;
    statusEl.className = kind || "";
  }

  // ----- geometry: map metres (y up) <-> canvas pixels (y down) -----------------------------
  function toScreen(p) {
    const v = state.view;
    return [v.ox + p[0] * v.scale, v.oy - p[1] * v.scale];
  }
  function toMap(x, y) {
    const v = state.view;
    return [(x - v.ox) / v.scale, (v.oy - y) / v.scale];
  }
  function fitView() {
    const segs = state.doc.segments;
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    for (const s of segs) {
      for (const p of [s.a, s.b]) {
        x0 = Math.min(x0, p[0]); x1 = Math.max(x1, p[0]);
        y0 = Math.min(y0, p[1]); y1 = Math.max(y1, p[1]);
      }
    }
    const w = canvas.clientWidth, h = canvas.clientHeight, pad = 30;
    const scale = Math.min((w - 2 * pad) / Math.max(x1 - x0, 1e-6),
                           (h - 2 * pad) / Math.max(y1 - y0, 1e-6));
    state.view = { scale: scale, ox: w / 2 - scale * (x0 + x1) / 2,
                   oy: h / 2 + scale * (y0 + y1) / 2 };
  }
  function distToSegment(px, py, s) {
    const a = toScreen(s.a), b = toScreen(s.b);
    const dx = b[0] - a[0], dy = b[1] - a[1];
    const len2 = dx * dx + dy * dy;
    let t = len2 > 0 ? ((px - a[0]) * dx + (py - a[1]) * dy) / len2 : 0;
    t = Math.max(0, Math.min(1, t));
    return Math.hypot(px - a[0] - t * dx, py - a[1] - t * dy);
  }
  function segmentAt(px, py) {
    let best = null, bestD = 8;
    for (const s of state.doc.segments) {
      const d = distToSegment(px, py, s);
      if (d < bestD) { best = s; bestD = d; }
    }
    return best;
  }
  function entropy(m) {
    if (!m) return Math.log(3);
    let e = 0;
    for (const p of m) if (p > 0) e -= p * Math.log(p);
    return e;
  }

  // ----- drawing ---------------------------------------------------------------------------
  function resize() {
    const r = window.devicePixelRatio || 1;
    canvas.width = canvas.clientWidth * r;
    canvas.height = canvas.clientHeight * r;
    ctx.setTransform(r, 0, 0, r, 0, 0);
  }
  function line(a, b, color, width, alpha, offset) {
    const p = toScreen(a), q = toScreen(b);
    const len = Math.hypot(q[0] - p[0], q[1] - p[1]) || 1;
    const nx = -(q[1] - p[1]) / len * offset, ny = (q[0] - p[0]) / len * offset;
    ctx.globalAlpha = alpha;
    ctx.strokeStyle = color;
    ctx.lineWidth = width;
    ctx.beginPath();
    ctx.moveTo(p[0] + nx, p[1] + ny);
    ctx.lineTo(q[0] + nx, q[1] + ny);
    ctx.stroke();
    ctx.globalAlpha = 1;
  }
  function draw() {
    if (!state.doc) return;
    ctx.clearRect(0, 0, canvas.clientWidth, canvas.clientHeight);
    ctx.setLineDash([6, 4]);
    for (const o of state.doc.outlines) {
      ctx.strokeStyle = o.kind === "hallway" ? "#90a4ae" : "#b39ddb";
      ctx.lineWidth = 1;
      ctx.beginPath();
      o.outline.forEach(function (p, i) {
        const q = toScreen(p);
        if (i === 0) ctx.moveTo(q[0], q[1]); else ctx.lineTo(q[0], q[1]);
      });
      ctx.closePath();
      ctx.stroke();
    }
    ctx.setLineDash([]);
    const next = nextSuggestion(false);
    for (const s of state.doc.segments) {
      const certainty = 1 - entropy(s.marginals) / Math.log(3);
      if (state.selected.has(s.id)) line(s.a, s.b, "#1e88e5", 9, 0.45, 0);
      line(s.a, s.b, s.label ? COLORS[s.label] : NONE, 4, 0.25 + 0.75 * certainty, 0);
      const t = state.truth[s.id];
      if (t) line(s.a, s.b, COLORS[t], 2, 1, 5);
      if (t !== state.saved[s.id]) line(s.a, s.b, "#ff9800", 1, 1, 8);
      if (next && next.id === s.id) {
        const m = toScreen([(s.a[0] + s.b[0]) / 2, (s.a[1] + s.b[1]) / 2]);
        ctx.strokeStyle = "#1e88e5";
        ctx.lineWidth = 2;
        ctx.beginPath();
        ctx.arc(m[0], m[1], 12, 0, 2 * Math.PI);
        ctx.stroke();
      }
    }
    if (state.box) {
      const b = state.box;
      ctx.strokeStyle = "#1e88e5";
      ctx.lineWidth = 1;
      ctx.strokeRect(b.x0, b.y0, b.x1 - b.x0, b.y1 - b.y0);
    }
    updateCounts();
    if (state.hover) showTip(state.hover.s, state.hover.x, state.hover.y);
  }
  function updateCounts() {
    let labelled = 0, dirty = 0;
    for (const s of state.doc.segments) {
      if (state.truth[s.id]) labelled += 1;
      if (state.truth[s.id] !== state.saved[s.id]) dirty += 1;
    }
    document.getElementById("counts").textContent =
      labelled + " of " + state.doc.segments.length + " with a true label, " +
      dirty + " unsaved, " + state.selected.size + " selected";
  }

  // ----- editing ---------------------------------------------------------------------------
  function apply(changes, stack) {
    for (const c of changes) state.truth[c.id] = stack === "undo" ? c.before : c.after;
  }
  function setLabel(code) {
    const changes = [];
    for (const id of state.selected) {
      const before = state.truth[id];
      if (before !== code) changes.push({ id: id, before: before, after: code });
    }
    if (!changes.length) return;
    apply(changes, "do");
    state.undo.push(changes);
    state.redo = [];
    setStatus(changes.length + " segment(s) set to " + (code || "no label") +
              " (unsaved)", "dirty");
    draw();
  }
  function undo() {
    const changes = state.undo.pop();
    if (!changes) return;
    apply(changes, "undo");
    state.redo.push(changes);
    draw();
  }
  function redo() {
    const changes = state.redo.pop();
    if (!changes) return;
    apply(changes, "do");
    state.undo.push(changes);
    draw();
  }
  // The best-ranked suggestion without a true label; with ``advance``, the one after the
  // single selected segment (so pressing Space again moves on), wrapping around.
  function nextSuggestion(advance) {
    if (!state.doc) return null;
    const open = state.doc.suggestions.filter(function (id) {
      return state.byId[id] && !state.truth[id];
    });
    if (!open.length) return null;
    if (!advance) return state.byId[open[0]];
    const current = state.selected.size === 1 ? Array.from(state.selected)[0] : null;
    return state.byId[open[(open.indexOf(current) + 1) % open.length]];
  }
  function gotoNext() {
    const s = nextSuggestion(true);
    if (!s) { setStatus("no suggestion left: every suggested segment has a true label"); return; }
    state.selected = new Set([s.id]);
    const m = toScreen([(s.a[0] + s.b[0]) / 2, (s.a[1] + s.b[1]) / 2]);
    state.view.ox += canvas.clientWidth / 2 - m[0];
    state.view.oy += canvas.clientHeight / 2 - m[1];
    setStatus("suggested: " + s.id);
    draw();
  }
  async function save() {
    if (state.saving) return;
    const labels = {};
    for (const s of state.doc.segments) {
      if (state.truth[s.id] !== state.saved[s.id]) labels[s.id] = state.truth[s.id] || null;
    }
    state.saving = true;
    setStatus("saving…");
    try {
      const r = await fetch("/api/save", {
        method: "POST",
        headers: { "Content-Type": "application/json", "X-Romap-Token": token },
        body: JSON.stringify({ base: state.doc.fingerprint, labels: labels }),
      });
      const reply = await r.json();
      if (!r.ok) { setStatus("not saved: " + reply.error, "error"); return; }
      state.doc.fingerprint = reply.fingerprint;
      for (const s of state.doc.segments) state.saved[s.id] = state.truth[s.id];
      setStatus("saved " + state.doc.name + ": " + reply.changed + " change(s), " +
                reply.labelled + " of " + reply.total + " with a true label", "ok");
    } catch (err) {
      setStatus("not saved: " + err, "error");
    } finally {
      state.saving = false;
      draw();
    }
  }

  // ----- input -----------------------------------------------------------------------------
  function showTip(s, x, y) {
    if (!s) { tip.hidden = true; return; }
    const m = s.marginals ? s.marginals.map(function (p) { return p.toFixed(2); }) : null;
    tip.textContent = "id " + s.id + "\nlength " + s.length.toFixed(2) + " m" +
      "\nhallway " + (s.hallway === null ? "none" : s.hallway) + " " + (s.side || "") +
      "\ntrue label " + (state.truth[s.id] || "none") +
      "\npredicted " + (s.label || "none") +
      (m ? "\nW " + m[0] + "  D " + m[1] + "  O " + m[2] : "\nno marginals");
    tip.style.left = (x + 14) + "px";
    tip.style.top = (y + 14) + "px";
    tip.hidden = false;
  }
  canvas.addEventListener("mousedown", function (e) {
    state.drag = { x: e.offsetX, y: e.offsetY, moved: false, box: e.shiftKey,
                   add: e.ctrlKey || e.metaKey || e.shiftKey };
  });
  canvas.addEventListener("mousemove", function (e) {
    const d = state.drag;
    if (d) {
      if (Math.abs(e.offsetX - d.x) + Math.abs(e.offsetY - d.y) > 3) d.moved = true;
      if (d.moved && d.box) {
        state.box = { x0: Math.min(d.x, e.offsetX), y0: Math.min(d.y, e.offsetY),
                      x1: Math.max(d.x, e.offsetX), y1: Math.max(d.y, e.offsetY) };
      } else if (d.moved) {
        state.view.ox += e.offsetX - d.x;
        state.view.oy += e.offsetY - d.y;
        d.x = e.offsetX; d.y = e.offsetY;
      }
      draw();
      return;
    }
    const s = segmentAt(e.offsetX, e.offsetY);
    state.hover = s ? { s: s, x: e.offsetX, y: e.offsetY } : null;
    showTip(s, e.offsetX, e.offsetY);
  });
  window.addEventListener("mouseup", function (e) {
    const d = state.drag;
    state.drag = null;
    if (!d) return;
    if (d.box && state.box) {
      const b = state.box;
      if (!d.add) state.selected.clear();
      for (const s of state.doc.segments) {
        const p = toScreen(s.a), q = toScreen(s.b);
        const inside = function (r) { return r[0] >= b.x0 && r[0] <= b.x1 &&
                                             r[1] >= b.y0 && r[1] <= b.y1; };
        if (inside(p) && inside(q)) state.selected.add(s.id);
      }
      state.box = null;
    } else if (!d.moved && e.target === canvas) {
      const s = segmentAt(e.offsetX, e.offsetY);
      if (!d.add) state.selected.clear();
      if (s) {
        if (d.add && state.selected.has(s.id)) state.selected.delete(s.id);
        else state.selected.add(s.id);
      }
    }
    draw();
  });
  canvas.addEventListener("wheel", function (e) {
    e.preventDefault();
    const f = Math.exp(-e.deltaY * 0.0015);
    const v = state.view;
    v.ox = e.offsetX - (e.offsetX - v.ox) * f;
    v.oy = e.offsetY - (e.offsetY - v.oy) * f;
    v.scale *= f;
    draw();
  }, { passive: false });
  window.addEventListener("keydown", function (e) {
    if (!state.doc) return;
    const k = e.key.toLowerCase();
    const mod = e.ctrlKey || e.metaKey;
    if (mod && k === "s") { e.preventDefault(); save(); }
    else if (mod && (k === "y" || (k === "z" && e.shiftKey))) { e.preventDefault(); redo(); }
    else if (mod && k === "z") { e.preventDefault(); undo(); }
    else if (mod) return;
    else if (k === "w" || k === "d" || k === "o") setLabel(k.toUpperCase());
    else if (k === "n" || k === "backspace" || k === "delete") setLabel(undefined);
    else if (k === " ") { e.preventDefault(); gotoNext(); }
    else if (k === "f") { fitView(); draw(); }
    else if (k === "escape") { state.selected.clear(); draw(); }
  });
  window.addEventListener("beforeunload", function (e) {
    for (const s of state.doc ? state.doc.segments : []) {
      if (state.truth[s.id] !== state.saved[s.id]) { e.preventDefault(); return; }
    }
  });
  window.addEventListener("resize", function () { resize(); draw(); });
  document.getElementById("undo").onclick = undo;
  document.getElementById("redo").onclick = redo;
  document.getElementById("next").onclick = gotoNext;
  document.getElementById("fit").onclick = function () { fitView(); draw(); };
  document.getElementById("save").onclick = save;

  // ----- start -----------------------------------------------------------------------------
  api.screenOf = function (id) {
    const s = state.byId[id];
    const r = canvas.getBoundingClientRect();
    const m = toScreen([(s.a[0] + s.b[0]) / 2, (s.a[1] + s.b[1]) / 2]);
    return [m[0] + r.left, m[1] + r.top];
  };
  fetch("/api/map").then(function (r) {
    if (!r.ok) throw new Error("the server refused the map (" + r.status + ")");
    return r.json();
  }).then(function (doc) {
    state.doc = doc;
    state.byId = {};
    for (const s of doc.segments) {
      state.byId[s.id] = s;
      state.truth[s.id] = s.truth || undefined;
      state.saved[s.id] = s.truth || undefined;
    }
    document.getElementById("title").textContent = "romap view: " + doc.name;
    document.title = "romap view: " + doc.name;
    resize();
    fitView();
    draw();
    setStatus(doc.segments.length + " segments, " + doc.suggestions.length +
              " suggestions (Space: next)");
    api.ready = true;
  }).catch(function (err) { setStatus("cannot load the map: " + err, "error"); });
})();
