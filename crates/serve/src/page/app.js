// petal's interactive page. The server keeps the mesh; the page keeps a
// copy by slot (vertex slot i, triangle slot t), brought up to date by the
// deltas each reply carries, and draws it on a canvas.
"use strict";

const $ = (id) => document.getElementById(id);

function message(text, kind) {
  const m = $("message");
  m.textContent = text || "";
  m.className = text ? kind : "";
}

// ---- one pane: a session, its copy of the mesh, its view --------------------

class Pane {
  constructor(section) {
    this.section = section;
    this.canvas = section.querySelector("canvas");
    this.statusBox = section.querySelector(".status");
    this.ctx = this.canvas.getContext("2d");
    this.id = null;
    this.version = 0;
    this.reset();
    this.view = { scale: 1, ox: 0, oy: 0 }; // screen = (world - o) * scale, y up
    this.queue = Promise.resolve();
    this.highlight = null;
    this.status = null;
    this.method = () => $("method").value;
    this.cache = null; // the last full drawing, for fluid pans
    this.stats = { lastUpdateMs: null, lastDrawMs: null, frames: [] };
    this.bindInput();
    new ResizeObserver(() => this.resize()).observe(section);
  }

  reset() {
    this.vx = new Float64Array(256);
    this.valive = new Uint8Array(128);
    this.tri = new Int32Array(384);
    this.tflags = new Uint8Array(128);
    this.talive = new Uint8Array(128);
    this.vslots = 0;
    this.tslots = 0;
  }

  grow(n) {
    if (n > this.valive.length) {
      let cap = this.valive.length;
      while (cap < n) cap *= 2;
      const vx = new Float64Array(cap * 2); vx.set(this.vx); this.vx = vx;
      const va = new Uint8Array(cap); va.set(this.valive); this.valive = va;
    }
  }

  growTriangles(n) {
    if (n > this.talive.length) {
      let cap = this.talive.length;
      while (cap < n) cap *= 2;
      const t = new Int32Array(cap * 3); t.set(this.tri); this.tri = t;
      const f = new Uint8Array(cap); f.set(this.tflags); this.tflags = f;
      const a = new Uint8Array(cap); a.set(this.talive); this.talive = a;
    }
  }

  // Applies a delta; returns the outlines of the triangles it removed or
  // rewrote (as they were), and the slots it wrote, for the highlight.
  apply(d) {
    const old = [], added = [];
    if (d.full) this.reset();
    const tr = d.triangles;
    if (!d.full) {
      const keep = (s) => {
        if (s < this.tslots && this.talive[s]) {
          const i = 3 * s;
          old.push(this.xy(this.tri[i]), this.xy(this.tri[i + 1]), this.xy(this.tri[i + 2]));
        }
      };
      for (const s of d.triangles_removed) keep(s);
      for (let k = 0; k < tr.length; k += 5) keep(tr[k]);
    }
    for (const s of d.vertices_removed) if (s < this.vslots) this.valive[s] = 0;
    const vs = d.vertices;
    for (let k = 0; k < vs.length; k += 3) {
      const s = vs[k];
      this.grow(s + 1);
      this.vx[2 * s] = vs[k + 1];
      this.vx[2 * s + 1] = vs[k + 2];
      this.valive[s] = 1;
      if (s >= this.vslots) this.vslots = s + 1;
    }
    for (const s of d.triangles_removed) if (s < this.tslots) this.talive[s] = 0;
    for (let k = 0; k < tr.length; k += 5) {
      const s = tr[k];
      this.growTriangles(s + 1);
      this.tri[3 * s] = tr[k + 1];
      this.tri[3 * s + 1] = tr[k + 2];
      this.tri[3 * s + 2] = tr[k + 3];
      this.tflags[s] = tr[k + 4];
      this.talive[s] = 1;
      if (s >= this.tslots) this.tslots = s + 1;
      added.push(s);
    }
    return { old, added };
  }

  xy(v) { return [this.vx[2 * v], this.vx[2 * v + 1]]; }

  // ---- talking to the server ----

  async post(path, body, raw) {
    const response = await fetch(path, {
      method: "POST",
      headers: { "Content-Type": raw ? "text/plain" : "application/json" },
      body: raw ? body : JSON.stringify(body),
    });
    let data = null;
    try { data = await response.json(); } catch (e) { data = { error: response.statusText }; }
    if (!response.ok) {
      const err = new Error(data.error || response.statusText);
      err.status = response.status;
      throw err;
    }
    return data;
  }

  async open(fork) {
    const data = await this.post("/api/session", fork ? { fork } : {});
    this.id = data.id;
    $("file").textContent = data.name;
    this.receive(data, true, undefined, true);
    return data;
  }

  // Requests go one at a time, each made against the version the person
  // saw when they clicked; a page that is behind gets the whole mesh again.
  send(request, clickedAt) {
    const version = this.version;
    this.queue = this.queue.then(async () => {
      try {
        const asked = performance.now();
        const reply = await this.post(`/api/session/${this.id}`, { version, mode: $("mode").value, ...request });
        this.stats.lastRequestMs = performance.now() - asked;
        this.receive(reply, false, clickedAt);
        return reply;
      } catch (e) {
        if (e.status === 409) {
          message("The page was behind the server (" + e.message + "); it has the whole mesh again.", "refused");
          await this.sync();
        } else if (e.status === 404) {
          message("The session had timed out; a new one was started.", "refused");
          await this.open();
        } else {
          message(e.message, "refused");
        }
        return null;
      }
    });
    return this.queue;
  }

  async sync() {
    const reply = await this.post(`/api/session/${this.id}`, { version: this.version, op: "sync" });
    this.receive(reply, false);
  }

  async load(name, text) {
    this.queue = this.queue.then(async () => {
      try {
        const reply = await this.post(`/api/session/${this.id}/load?name=${encodeURIComponent(name)}`, text, true);
        $("file").textContent = name;
        this.receive(reply, false, undefined, true);
        message(`Opened ${name}: ${reply.status.vertices} vertices, ${reply.status.triangles} triangles.`, "note");
      } catch (e) {
        message(e.message, "refused");
      }
    });
    return this.queue;
  }

  receive(reply, first, clickedAt, refit) {
    this.version = reply.version;
    // What was under the mouse may be gone; the next move finds it again.
    this.hover = null;
    this.status = reply.status;
    const { old, added } = this.apply(reply.delta);
    if (reply.refused) message(reply.refused, "refused");
    else if (reply.note) message(reply.note, "note");
    else if (!first && this === panes[0]) message("");
    const h = reply.highlight || {};
    const marked = !first && !reply.delta.full && (old.length || added.length || h.stab || h.unremovable || (h.steiner && h.steiner.length));
    this.highlight = marked ? { old, added, stab: h.stab, unremovable: h.unremovable, lids: h.lids || [], flips: h.flips || [], steiner: h.steiner || [], until: performance.now() + HIGHLIGHT_MS } : null;
    this.showStatus();
    const region = marked && !refit ? this.dirtyRegion(old, added, h) : null;
    if (refit) this.fit();
    else if (region && this.cache && !this.drawing && added.length + old.length / 3 < 5000) this.drawChange(old, added, region);
    else this.draw(false, region);
    // Click to redrawn frame: the frame after the drawing above.
    if (clickedAt !== undefined) requestAnimationFrame(() => { this.stats.lastUpdateMs = performance.now() - clickedAt; });
    if (this.highlight) setTimeout(() => this.draw(false, region), HIGHLIGHT_MS + 20);
    updateButtons();
  }

  showStatus() {
    const s = this.status;
    if (!s) return;
    let text = `${s.vertices} vertices, ${s.triangles} triangles${s.delaunay ? ", Delaunay" : ""}`;
    if (s.refine) {
      const r = s.refine;
      const parts = r.steiner.map((n, k) => n ? `${KIND_NAMES[k]} ${n}` : null).filter(Boolean);
      text += `\nSteiner points: ${parts.join(", ") || "none"}${r.deleted ? `, deleted ${r.deleted}` : ""}`;
      text += `\nangles ${r.min_angle.toFixed(2)}°–${r.max_angle.toFixed(2)}°, bad ${r.bad}${r.unfixable ? `, unfixable ${r.unfixable}` : ""}${r.done ? ", done" : ""}`;
    }
    this.statusBox.textContent = text;
  }

  // ---- the view ----

  resize() {
    const dpr = window.devicePixelRatio || 1;
    const w = this.section.clientWidth, h = this.section.clientHeight;
    this.canvas.width = Math.max(1, Math.round(w * dpr));
    this.canvas.height = Math.max(1, Math.round(h * dpr));
    this.draw();
  }

  fit() {
    let lo = [Infinity, Infinity], hi = [-Infinity, -Infinity];
    for (let v = 0; v < this.vslots; v++) {
      if (!this.valive[v]) continue;
      const x = this.vx[2 * v], y = this.vx[2 * v + 1];
      lo = [Math.min(lo[0], x), Math.min(lo[1], y)];
      hi = [Math.max(hi[0], x), Math.max(hi[1], y)];
    }
    if (!(lo[0] <= hi[0])) { lo = [0, 0]; hi = [1, 1]; }
    const w = this.section.clientWidth || 600, h = this.section.clientHeight || 400;
    const span = Math.max(hi[0] - lo[0], hi[1] - lo[1], 1e-300);
    this.view.scale = 0.9 * Math.min(w / Math.max(hi[0] - lo[0], span * 1e-9), h / Math.max(hi[1] - lo[1], span * 1e-9));
    this.view.ox = (lo[0] + hi[0]) / 2 - w / 2 / this.view.scale;
    this.view.oy = (lo[1] + hi[1]) / 2 - h / 2 / this.view.scale;
    this.draw();
  }

  toScreen(x, y) {
    const h = this.section.clientHeight;
    return [(x - this.view.ox) * this.view.scale, h - (y - this.view.oy) * this.view.scale];
  }

  toWorld(sx, sy) {
    const h = this.section.clientHeight;
    return [sx / this.view.scale + this.view.ox, (h - sy) / this.view.scale + this.view.oy];
  }

  // ---- what is under the mouse ----

  // The nearest vertex within `radius` CSS pixels of a screen point, by a
  // scan in mesh coordinates (no allocation: a click on 1e6 triangles
  // stays a few milliseconds).
  vertexAt(sx, sy, radius) {
    const [wx, wy] = this.toWorld(sx, sy), r = radius / this.view.scale;
    let best = null, bestD = r * r;
    const vx = this.vx, alive = this.valive;
    for (let v = 0; v < this.vslots; v++) {
      if (!alive[v]) continue;
      const dx = vx[2 * v] - wx, dy = vx[2 * v + 1] - wy;
      const d = dx * dx + dy * dy;
      if (d <= bestD) { bestD = d; best = v; }
    }
    return best;
  }

  // The nearest edge within `radius` CSS pixels, skipping each triangle
  // whose box is farther away.
  edgeAt(sx, sy, radius) {
    const [wx, wy] = this.toWorld(sx, sy), r = radius / this.view.scale;
    let best = null, bestD = r * r;
    const vx = this.vx, tri = this.tri;
    const consider = (a, b) => {
      const ax = vx[2 * a], ay = vx[2 * a + 1], dx = vx[2 * b] - ax, dy = vx[2 * b + 1] - ay;
      const len = dx * dx + dy * dy;
      if (len === 0) return;
      const u = Math.max(0, Math.min(1, ((wx - ax) * dx + (wy - ay) * dy) / len));
      const ex = ax + u * dx - wx, ey = ay + u * dy - wy, d = ex * ex + ey * ey;
      if (d <= bestD) { bestD = d; best = [a, b]; }
    };
    // Plain comparisons, the arrays hoisted: this loop is the click's cost.
    const alive = this.talive, n = this.tslots;
    const xlo = wx - r, xhi = wx + r, ylo = wy - r, yhi = wy + r;
    for (let t = 0; t < n; t++) {
      if (!alive[t]) continue;
      const i = 3 * t, a = tri[i], b = tri[i + 1], c = tri[i + 2];
      const xa = vx[2 * a], xb = vx[2 * b], xc = vx[2 * c];
      if ((xa < xlo && xb < xlo && xc < xlo) || (xa > xhi && xb > xhi && xc > xhi)) continue;
      const ya = vx[2 * a + 1], yb = vx[2 * b + 1], yc = vx[2 * c + 1];
      if ((ya < ylo && yb < ylo && yc < ylo) || (ya > yhi && yb > yhi && yc > yhi)) continue;
      consider(a, b); consider(b, c); consider(c, a);
    }
    return best;
  }

  hit(sx, sy) {
    const vertex = this.vertexAt(sx, sy, 7);
    return { vertex, edge: vertex === null ? this.edgeAt(sx, sy, 4) : null };
  }

  bindInput() {
    const c = this.canvas;
    c.addEventListener("contextmenu", (e) => e.preventDefault());
    c.addEventListener("pointerdown", (e) => {
      c.setPointerCapture(e.pointerId);
      const r = c.getBoundingClientRect();
      const sx = e.clientX - r.left, sy = e.clientY - r.top;
      const pan = e.button !== 0 || e.altKey;
      this.drag = { button: pan ? 1 : 0, sx, sy, x: sx, y: sy, moved: false, view: { ...this.view }, from: pan ? null : this.vertexAt(sx, sy, 7) };
    });
    c.addEventListener("pointermove", (e) => {
      const r = c.getBoundingClientRect();
      const x = e.clientX - r.left, y = e.clientY - r.top;
      const d = this.drag;
      if (d) {
        d.x = x; d.y = y;
        if (Math.hypot(x - d.sx, y - d.sy) > 4) d.moved = true;
        if (d.button === 1) {
          this.view.ox = d.view.ox - (x - d.sx) / this.view.scale;
          this.view.oy = d.view.oy + (y - d.sy) / this.view.scale;
          this.draw(true);
        } else if (d.moved) {
          this.draw(true);
        }
        return;
      }
      if (this.tslots <= 60000) {
        const before = JSON.stringify(this.hover);
        this.hover = this.hit(x, y);
        if (JSON.stringify(this.hover) !== before) this.draw(true);
      }
    });
    c.addEventListener("pointerup", (e) => {
      const d = this.drag;
      this.drag = null;
      if (!d) return;
      const clickedAt = performance.now();
      const r = c.getBoundingClientRect();
      const x = e.clientX - r.left, y = e.clientY - r.top;
      if (d.button === 1) { this.draw(); return; }
      if (!d.moved) {
        const h = this.hit(x, y);
        this.stats.lastHitMs = performance.now() - clickedAt;
        if (h.vertex !== null) this.send({ op: "delete_vertex", v: h.vertex }, clickedAt);
        else if (h.edge) this.send({ op: e.shiftKey ? "delete_closed_edge" : "delete_edge", a: h.edge[0], b: h.edge[1] }, clickedAt);
        else { const [wx, wy] = this.toWorld(x, y); this.send({ op: "insert_vertex", x: wx, y: wy }, clickedAt); }
        return;
      }
      const to = this.vertexAt(x, y, 9);
      if (d.from !== null && to !== null && to !== d.from) {
        this.send({ op: "insert_edge", a: d.from, b: to }, clickedAt);
      } else if (d.from === null) {
        const [x1, y1] = this.toWorld(d.sx, d.sy), [x2, y2] = to !== null ? this.xy(to) : this.toWorld(x, y);
        this.send({ op: "insert_closed_edge", x1, y1, x2, y2 }, clickedAt);
      } else {
        this.draw();
      }
    });
    c.addEventListener("pointerleave", () => { if (this.hover) { this.hover = null; this.draw(); } });
    let settle = null;
    c.addEventListener("wheel", (e) => {
      e.preventDefault();
      const r = c.getBoundingClientRect();
      const sx = e.clientX - r.left, sy = e.clientY - r.top;
      const [wx, wy] = this.toWorld(sx, sy);
      this.view.scale *= Math.exp(-e.deltaY * 0.0015);
      const [nx, ny] = this.toWorld(sx, sy);
      this.view.ox += wx - nx; this.view.oy += wy - ny;
      this.draw(true);
      clearTimeout(settle);
      settle = setTimeout(() => this.draw(), 120);
    }, { passive: false });
  }

  refine(steps, resume, method) {
    const num = (id) => { const v = $(id).value.trim(); return v === "" ? null : Number(v); };
    return this.send({ op: "refine", method, min_angle: num("min-angle") ?? 0, max_angle: num("max-angle"), max_area: num("max-area"), relocate: $("relocate").checked, steps, resume });
  }
}

Object.assign(Pane.prototype, Drawing);

// ---- the page ---------------------------------------------------------------

const panes = [new Pane($("pane-left")), new Pane($("pane-right"))];
panes[1].method = () => $("method2").value;

function updateButtons() {
  const s = panes[0].status;
  $("undo").disabled = !s || s.undo === 0;
  $("redo").disabled = !s || s.redo === 0;
  for (const a of document.querySelectorAll("#downloads a")) {
    a.href = panes[0].id ? `/api/session/${panes[0].id}/download/mesh.${a.dataset.ext}` : "#";
  }
}

function active() { return $("compare").checked ? panes : [panes[0]]; }

async function refineAll(steps) {
  const running = active();
  if (steps !== null) {
    await Promise.all(running.map((p) => p.refine(steps, false, p.method())));
    return;
  }
  // To the end, a slice at a time, drawing between slices.
  await Promise.all(running.map(async (p) => {
    let reply = await p.refine(null, false, p.method());
    while (reply && reply.status.refine && !reply.status.refine.done && !reply.refused) {
      reply = await p.refine(null, true, p.method());
    }
  }));
}

$("step1").onclick = () => refineAll(1);
$("step10").onclick = () => refineAll(10);
$("step-all").onclick = () => refineAll(null);
$("undo").onclick = () => panes[0].send({ op: "undo" });
$("redo").onclick = () => panes[0].send({ op: "redo" });
$("fit").onclick = () => active().forEach((p) => p.fit());
$("numbers").onchange = () => active().forEach((p) => p.draw());
$("compare").onchange = async () => {
  const right = panes[1];
  right.section.hidden = !$("compare").checked;
  if ($("compare").checked) {
    await panes[0].queue;
    await right.open(panes[0].id);
  } else if (right.id) {
    navigator.sendBeacon(`/api/session/${right.id}/close`);
    right.id = null;
  }
  // Each pane fits its mesh into its new width, after the layout.
  requestAnimationFrame(() => active().forEach((p) => { p.resize(); p.fit(); }));
};

async function openFile(file) {
  if (!file) return;
  const started = performance.now();
  const text = await file.text();
  await panes[0].load(file.name, text);
  requestAnimationFrame(() => { panes[0].stats.lastLoadMs = performance.now() - started; });
  if ($("compare").checked) { await panes[1].open(panes[0].id); }
}
$("open").onchange = (e) => { const file = e.target.files[0]; e.target.value = ""; openFile(file); };
document.addEventListener("dragover", (e) => { e.preventDefault(); document.body.classList.add("dragging"); });
document.addEventListener("dragleave", () => document.body.classList.remove("dragging"));
document.addEventListener("drop", (e) => {
  e.preventDefault();
  document.body.classList.remove("dragging");
  openFile(e.dataTransfer.files[0]);
});
document.addEventListener("keydown", (e) => {
  if (e.target.tagName === "INPUT") return;
  if ((e.ctrlKey || e.metaKey) && e.key === "z") { e.preventDefault(); panes[0].send({ op: "undo" }); }
  else if ((e.ctrlKey || e.metaKey) && e.key === "y") { e.preventDefault(); panes[0].send({ op: "redo" }); }
  else if (e.key === "f") active().forEach((p) => p.fit());
});
window.addEventListener("pagehide", () => {
  for (const p of panes) if (p.id) navigator.sendBeacon(`/api/session/${p.id}/close`);
});

// For the browser tests and for anyone curious: the panes' state.
window.petal = {
  panes,
  ready: panes[0].open().then(() => updateButtons()).catch((e) => message(e.message, "refused")),
  // The page's copy of a pane's mesh: live triangles as vertex coordinates.
  triangles(k) {
    const p = panes[k || 0], out = [];
    for (let t = 0; t < p.tslots; t++) if (p.talive[t]) {
      out.push([p.xy(p.tri[3 * t]), p.xy(p.tri[3 * t + 1]), p.xy(p.tri[3 * t + 2]), p.tflags[t]]);
    }
    return out;
  },
  // Where a mesh point is in the window (for clicks by a test).
  viewportOf(k, x, y) {
    const p = panes[k || 0], r = p.canvas.getBoundingClientRect(), [sx, sy] = p.toScreen(x, y);
    return [r.left + sx, r.top + sy];
  },
  // The canvas pixel at a mesh point, as [r, g, b, a].
  pixelAt(k, x, y) {
    const p = panes[k || 0], [sx, sy] = p.toScreen(x, y), dpr = window.devicePixelRatio || 1;
    return Array.from(p.ctx.getImageData(Math.round(sx * dpr), Math.round(sy * dpr), 1, 1).data);
  },
};
