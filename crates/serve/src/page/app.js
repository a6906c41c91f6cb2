// petal's interactive page. The server keeps the mesh; the page keeps a
// copy by slot (vertex slot i, triangle slot t), brought up to date by the
// deltas each reply carries, and draws it on a canvas.
"use strict";

const CONSTRAINED = 0b111, OUTSIDE = 1 << 3, BAD = 1 << 4, HULL0 = 1 << 5, HULL1 = 1 << 6, HULL2 = 1 << 7;
const KIND_COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"];
const KIND_NAMES = ["segment", "circumcentre", "off-centre", "Voronoi edge", "sink", "relocated"];
const HIGHLIGHT_MS = 1400;
// Sub-pixel triangles' colours as little-endian RGBA words: the fills
// mixed with the edge colour (#6d7f95), as a dense mesh looks.
const rgba = (r, g, b) => ((255 << 24) | (b << 16) | (g << 8) | r) >>> 0;
const RASTER_DOMAIN = rgba(0xab, 0xb8, 0xc6), RASTER_OUTSIDE = rgba(0xad, 0xb3, 0xbc), RASTER_BAD = rgba(0xb1, 0x91, 0x9c);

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

  // The mesh as drawn now, in CSS pixels. `quick` draws the last full
  // drawing moved and scaled (during a pan or a zoom), redrawn after;
  // `region` ({x0, y0, x1, y1}, CSS pixels) redraws only that rectangle
  // (what an update changed), so an update on a large mesh costs the
  // triangles near it, not the whole mesh.
  draw(quick, region) {
    const started = performance.now();
    const ctx = this.ctx, dpr = window.devicePixelRatio || 1;
    const W = this.section.clientWidth, H = this.section.clientHeight;
    if (quick && this.cache) {
      this.job = (this.job || 0) + 1;
      this.drawing = false;
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
      // The cached frame's pixel (x, y) is now at (k x + tx, k y + ty).
      const c = this.cache, s = this.view.scale, k = s / c.scale;
      const tx = (c.ox - this.view.ox) * s, ty = H * (1 - k) - (c.oy - this.view.oy) * s;
      ctx.setTransform(dpr * k, 0, 0, dpr * k, dpr * tx, dpr * ty);
      ctx.drawImage(c.canvas, 0, 0, c.canvas.width / dpr, c.canvas.height / dpr);
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      const ox = this.view.ox, oy = this.view.oy;
      this.drawHover(ctx, (v) => (this.vx[2 * v] - ox) * s, (v) => H - (this.vx[2 * v + 1] - oy) * s);
      this.recordFrame(started, true);
      return;
    }
    const partial = !!region && !!this.cache;
    const R = partial ? region : { x0: 0, y0: 0, x1: W, y1: H };
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    if (partial) {
      // Start from the full frame without its hover marks.
      ctx.save();
      ctx.beginPath(); ctx.rect(R.x0, R.y0, R.x1 - R.x0, R.y1 - R.y0); ctx.clip();
      ctx.clearRect(R.x0, R.y0, R.x1 - R.x0, R.y1 - R.y0);
    } else {
      ctx.clearRect(0, 0, W, H);
    }
    const s = this.view.scale, ox = this.view.ox, oy = this.view.oy;
    const X = (v) => (this.vx[2 * v] - ox) * s, Y = (v) => H - (this.vx[2 * v + 1] - oy) * s;
    const tri = this.tri, flags = this.tflags, alive = this.talive;
    // Paths of at most BATCH pieces: one huge Path2D costs the browser
    // time quadratic in its size.
    const BATCH = 2000;
    const layers = [
      { fill: "#e9f0f7" }, { fill: "#ececec" }, { fill: "#f4a3a3" },
      { stroke: "#6d7f95", width: 0.7 }, { stroke: "#1b3a73", width: 2 },
    ];
    let drawn = 0;
    // Sub-pixel triangles go to a raster of the canvas's pixels (RGBA,
    // little-endian words), drawn under the paths at the end.
    let raster = null;
    const rw = this.canvas.width, rh = this.canvas.height;
    // The region in mesh coordinates, to skip triangles before any
    // transform.
    const wx0 = R.x0 / s + ox, wx1 = R.x1 / s + ox, wy0 = (H - R.y1) / s + oy, wy1 = (H - R.y0) / s + oy;
    const vx = this.vx;
    const paintSlice = (from, to) => {
    const paths = layers.map(() => ({ path: new Path2D(), n: 0, done: [] }));
    const add = (k) => {
      const p = paths[k];
      if (++p.n === BATCH) { p.done.push(p.path); p.path = new Path2D(); p.n = 0; }
      return p.path;
    };
    for (let t = from; t < to; t++) {
      if (!alive[t]) continue;
      const a = tri[3 * t], b = tri[3 * t + 1], c = tri[3 * t + 2];
      const xa = vx[2 * a], xb = vx[2 * b], xc = vx[2 * c], ya = vx[2 * a + 1], yb = vx[2 * b + 1], yc = vx[2 * c + 1];
      if ((xa > wx1 && xb > wx1 && xc > wx1) || (xa < wx0 && xb < wx0 && xc < wx0) || (ya > wy1 && yb > wy1 && yc > wy1) || (ya < wy0 && yb < wy0 && yc < wy0)) continue;
      const ax = (xa - ox) * s, ay = H - (ya - oy) * s, bx = (xb - ox) * s, by = H - (yb - oy) * s, cx = (xc - ox) * s, cy = H - (yc - oy) * s;
      drawn++;
      const f = flags[t];
      const tiny = Math.max(ax, bx, cx) - Math.min(ax, bx, cx) < 1.5 && Math.max(ay, by, cy) - Math.min(ay, by, cy) < 1.5;
      if (tiny && !(f & CONSTRAINED)) {
        // Below a pixel a triangle is its pixels in a raster, in the
        // colour of a fill seen through its edges: a million of them cost
        // milliseconds, not seconds of paths.
        if (!raster) raster = new Uint32Array(rw * rh);
        const colour = f & OUTSIDE ? RASTER_OUTSIDE : f & BAD ? RASTER_BAD : RASTER_DOMAIN;
        const x0 = Math.max(0, Math.floor(Math.min(ax, bx, cx) * dpr)), x1 = Math.min(rw - 1, Math.floor(Math.max(ax, bx, cx) * dpr));
        const y0 = Math.max(0, Math.floor(Math.min(ay, by, cy) * dpr)), y1 = Math.min(rh - 1, Math.floor(Math.max(ay, by, cy) * dpr));
        for (let y = y0; y <= y1; y++) for (let x = x0; x <= x1; x++) raster[y * rw + x] = colour;
        continue;
      }
      const fill = add(f & OUTSIDE ? 1 : f & BAD ? 2 : 0);
      fill.moveTo(ax, ay); fill.lineTo(bx, by); fill.lineTo(cx, cy); fill.closePath();
      // Each edge once: from the side where it runs from the lower slot,
      // or from its only side on the hull.
      if (!tiny) {
        const edges = add(3);
        if (a < b || f & HULL2) { edges.moveTo(ax, ay); edges.lineTo(bx, by); }
        if (b < c || f & HULL0) { edges.moveTo(bx, by); edges.lineTo(cx, cy); }
        if (c < a || f & HULL1) { edges.moveTo(cx, cy); edges.lineTo(ax, ay); }
      }
      if (f & CONSTRAINED) {
        const segments = add(4);
        if (f & 1) { segments.moveTo(bx, by); segments.lineTo(cx, cy); }
        if (f & 2) { segments.moveTo(cx, cy); segments.lineTo(ax, ay); }
        if (f & 4) { segments.moveTo(ax, ay); segments.lineTo(bx, by); }
      }
    }
    layers.forEach((layer, k) => {
      const all = paths[k].done.concat([paths[k].path]);
      if (layer.fill) { ctx.fillStyle = layer.fill; for (const p of all) ctx.fill(p); }
      else { ctx.lineWidth = layer.width; ctx.strokeStyle = layer.stroke; for (const p of all) ctx.stroke(p); }
    });
    };
    const finish = () => {
    if (raster) {
      const image = new ImageData(new Uint8ClampedArray(raster.buffer), rw, rh);
      const layer = document.createElement("canvas");
      layer.width = rw; layer.height = rh;
      layer.getContext("2d").putImageData(image, 0, 0);
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.drawImage(layer, 0, 0);
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    }
    this.drawHighlight(ctx, X, Y, s, ox, oy, H);
    if (!partial) {
      let visible = 0;
      for (let v = 0; v < this.vslots; v++) {
        if (!this.valive[v]) continue;
        const x = X(v), y = Y(v);
        if (x >= 0 && x <= W && y >= 0 && y <= H) visible++;
      }
      this.visibleVertices = visible;
    }
    if (this.visibleVertices <= 4000) {
      ctx.fillStyle = "#1d2b3a";
      const dots = new Path2D();
      const numbers = $("numbers").checked && this.visibleVertices <= 1500;
      ctx.font = "11px system-ui, sans-serif";
      for (let v = 0; v < this.vslots; v++) {
        if (!this.valive[v]) continue;
        const x = X(v), y = Y(v);
        if (x < R.x0 - 5 || x > R.x1 + 5 || y < R.y0 - 5 || y > R.y1 + 5) continue;
        dots.moveTo(x + 2.2, y); dots.arc(x, y, 2.2, 0, 2 * Math.PI);
        if (numbers) ctx.fillText(String(v), x + 4, y - 4);
      }
      ctx.fill(dots);
    }
    if (partial) ctx.restore();
    this.saveCache(partial ? R : null);
    this.drawHover(ctx, X, Y);
    this.drawn = drawn;
      this.recordFrame(started, false);
      this.drawing = false;
    };
    // A large mesh is drawn in slices, one per animation frame, so that the
    // page stays responsive (a pan or a new drawing cancels the rest).
    const SLICE = 40000;
    const job = (this.job = (this.job || 0) + 1);
    if (partial || this.tslots <= SLICE) {
      paintSlice(0, this.tslots);
      finish();
      return;
    }
    this.drawing = true;
    let from = 0;
    const next = () => {
      if (job !== this.job) return;
      const sliceStarted = performance.now();
      paintSlice(from, Math.min(this.tslots, from + SLICE));
      from += SLICE;
      this.stats.longestSliceMs = Math.max(this.stats.longestSliceMs || 0, performance.now() - sliceStarted);
      if (from < this.tslots) requestAnimationFrame(next); else finish();
    };
    this.stats.longestSliceMs = 0;
    next();
  }

  // An update redrawn at the cost of the change: inside the outlines of
  // the triangles it removed or rewrote and of those it wrote (which tile
  // the same area, more where the hull grew), the new triangles are
  // painted with every edge and corner, over the last full frame.
  drawChange(old, added, region) {
    const started = performance.now();
    const ctx = this.ctx, dpr = window.devicePixelRatio || 1, H = this.section.clientHeight;
    const s = this.view.scale, ox = this.view.ox, oy = this.view.oy;
    const X = (v) => (this.vx[2 * v] - ox) * s, Y = (v) => H - (this.vx[2 * v + 1] - oy) * s;
    const P = (p) => [(p[0] - ox) * s, H - (p[1] - oy) * s];
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    // Restore the region from the frame without this pane's last hover.
    ctx.save();
    ctx.beginPath(); ctx.rect(region.x0, region.y0, region.x1 - region.x0, region.y1 - region.y0); ctx.clip();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
    ctx.drawImage(this.cache.canvas, 0, 0);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const area = new Path2D();
    for (let k = 0; k < old.length; k += 3) {
      const [a, b, c] = [P(old[k]), P(old[k + 1]), P(old[k + 2])];
      area.moveTo(a[0], a[1]); area.lineTo(b[0], b[1]); area.lineTo(c[0], c[1]); area.closePath();
    }
    const fills = [new Path2D(), new Path2D(), new Path2D()], edges = new Path2D(), segments = new Path2D();
    const corners = new Set();
    for (const t of added) {
      if (!this.talive[t]) continue;
      const a = this.tri[3 * t], b = this.tri[3 * t + 1], c = this.tri[3 * t + 2], f = this.tflags[t];
      const ax = X(a), ay = Y(a), bx = X(b), by = Y(b), cx = X(c), cy = Y(c);
      area.moveTo(ax, ay); area.lineTo(bx, by); area.lineTo(cx, cy); area.closePath();
      const fill = fills[f & OUTSIDE ? 1 : f & BAD ? 2 : 0];
      fill.moveTo(ax, ay); fill.lineTo(bx, by); fill.lineTo(cx, cy); fill.closePath();
      edges.moveTo(ax, ay); edges.lineTo(bx, by); edges.lineTo(cx, cy); edges.closePath();
      if (f & 1) { segments.moveTo(bx, by); segments.lineTo(cx, cy); }
      if (f & 2) { segments.moveTo(cx, cy); segments.lineTo(ax, ay); }
      if (f & 4) { segments.moveTo(ax, ay); segments.lineTo(bx, by); }
      corners.add(a); corners.add(b); corners.add(c);
    }
    ctx.save();
    ctx.clip(area);
    ctx.clearRect(region.x0, region.y0, region.x1 - region.x0, region.y1 - region.y0);
    ctx.fillStyle = "#e9f0f7"; ctx.fill(fills[0]);
    ctx.fillStyle = "#ececec"; ctx.fill(fills[1]);
    ctx.fillStyle = "#f4a3a3"; ctx.fill(fills[2]);
    ctx.restore();
    ctx.lineWidth = 0.7; ctx.strokeStyle = "#6d7f95"; ctx.stroke(edges);
    ctx.lineWidth = 2; ctx.strokeStyle = "#1b3a73"; ctx.stroke(segments);
    this.drawHighlight(ctx, X, Y, s, ox, oy, H);
    if (this.visibleVertices <= 4000) {
      const dots = new Path2D();
      const numbers = $("numbers").checked && this.visibleVertices <= 1500;
      ctx.fillStyle = "#1d2b3a";
      ctx.font = "11px system-ui, sans-serif";
      for (const v of corners) {
        const x = X(v), y = Y(v);
        dots.moveTo(x + 2.2, y); dots.arc(x, y, 2.2, 0, 2 * Math.PI);
        if (numbers) ctx.fillText(String(v), x + 4, y - 4);
      }
      ctx.fill(dots);
    }
    ctx.restore();
    this.saveCache(region);
    this.drawHover(ctx, X, Y);
    this.recordFrame(started, false);
  }

  // The screen rectangle (CSS pixels, with a margin) of an update: the
  // triangles it removed or rewrote, as they were, and those it wrote.
  dirtyRegion(old, added, h) {
    const W = this.section.clientWidth, H = this.section.clientHeight;
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    const take = (x, y) => {
      const [sx, sy] = this.toScreen(x, y);
      x0 = Math.min(x0, sx); y0 = Math.min(y0, sy); x1 = Math.max(x1, sx); y1 = Math.max(y1, sy);
    };
    for (const p of old) take(p[0], p[1]);
    for (const t of added) for (let k = 0; k < 3; k++) { const v = this.tri[3 * t + k]; take(this.vx[2 * v], this.vx[2 * v + 1]); }
    for (let k = 0; k + 2 < (h.steiner || []).length; k += 3) take(h.steiner[k], h.steiner[k + 1]);
    for (const pair of [h.stab, h.unremovable, ...(h.lids || []), ...(h.flips || [])]) if (pair) for (const v of pair) take(this.vx[2 * v], this.vx[2 * v + 1]);
    if (!(x0 <= x1)) return null;
    // The margin covers vertex dots, their numbers and thick strokes.
    // Whole pixels: a clip along a fractional edge would blend a faint line.
    const m = 24;
    return { x0: Math.max(0, Math.floor(x0 - m)), y0: Math.max(0, Math.floor(y0 - m)), x1: Math.min(W, Math.ceil(x1 + m)), y1: Math.min(H, Math.ceil(y1 + m)) };
  }

  recordFrame(started, quick) {
    const ms = performance.now() - started;
    this.stats.lastDrawMs = ms;
    this.stats.frames.push({ ms, quick });
    if (this.stats.frames.length > 500) this.stats.frames.shift();
  }

  // A copy of the frame for pans and for region redraws (none for small
  // meshes, which redraw faster than they copy). After a region redraw
  // only that rectangle is copied, into the same canvas.
  saveCache(region) {
    if (this.tslots < 20000) { this.cache = null; return; }
    const dpr = window.devicePixelRatio || 1, w = this.canvas.width, h = this.canvas.height;
    const v = this.view, c = this.cache;
    const same = c && c.canvas.width === w && c.canvas.height === h && c.scale === v.scale && c.ox === v.ox && c.oy === v.oy;
    if (same && region) {
      const x = Math.floor(region.x0 * dpr), y = Math.floor(region.y0 * dpr);
      const rw = Math.min(w - x, Math.ceil((region.x1 - region.x0) * dpr) + 2), rh = Math.min(h - y, Math.ceil((region.y1 - region.y0) * dpr) + 2);
      if (rw > 0 && rh > 0) {
        c.ctx.clearRect(x, y, rw, rh);
        c.ctx.drawImage(this.canvas, x, y, rw, rh, x, y, rw, rh);
      }
      return;
    }
    const canvas = c && c.canvas.width === w && c.canvas.height === h ? c.canvas : document.createElement("canvas");
    if (canvas.width !== w || canvas.height !== h) { canvas.width = w; canvas.height = h; }
    const ctx = canvas.getContext("2d");
    ctx.clearRect(0, 0, w, h);
    ctx.drawImage(this.canvas, 0, 0);
    this.cache = { canvas, ctx, scale: v.scale, ox: v.ox, oy: v.oy };
  }

  drawHighlight(ctx, X, Y, s, ox, oy, H) {
    const h = this.highlight;
    if (!h || performance.now() > h.until) { this.highlight = null; return; }
    const P = (p) => [(p[0] - ox) * s, H - (p[1] - oy) * s];
    if (h.old.length) {
      const hole = new Path2D();
      for (let k = 0; k < h.old.length; k += 3) {
        const [a, b, c] = [P(h.old[k]), P(h.old[k + 1]), P(h.old[k + 2])];
        hole.moveTo(a[0], a[1]); hole.lineTo(b[0], b[1]); hole.lineTo(c[0], c[1]); hole.closePath();
      }
      ctx.setLineDash([4, 3]); ctx.lineWidth = 1.2; ctx.strokeStyle = "#e07b00"; ctx.stroke(hole); ctx.setLineDash([]);
    }
    if (h.added.length) {
      const fresh = new Path2D();
      for (const t of h.added) {
        if (!this.talive[t]) continue;
        const a = this.tri[3 * t], b = this.tri[3 * t + 1], c = this.tri[3 * t + 2];
        fresh.moveTo(X(a), Y(a)); fresh.lineTo(X(b), Y(b)); fresh.lineTo(X(c), Y(c)); fresh.closePath();
      }
      ctx.fillStyle = "rgba(60, 170, 80, 0.28)"; ctx.fill(fresh);
      ctx.lineWidth = 1; ctx.strokeStyle = "#2f8a3e"; ctx.stroke(fresh);
    }
    const line = (pair, colour, width) => {
      if (!pair) return;
      const [a, b] = pair;
      ctx.beginPath(); ctx.moveTo(X(a), Y(a)); ctx.lineTo(X(b), Y(b));
      ctx.lineWidth = width; ctx.strokeStyle = colour; ctx.stroke();
    };
    for (const lid of h.lids || []) line(lid, "#b35c00", 3);
    ctx.setLineDash([5, 3]);
    for (const flip of h.flips || []) line(flip, "#1f6fd1", 2.5);
    ctx.setLineDash([]);
    line(h.stab, "#c2189b", 3.5);
    line(h.unremovable, "#d11a1a", 4);
    for (let k = 0; k < h.steiner.length; k += 3) {
      const [x, y] = P([h.steiner[k], h.steiner[k + 1]]);
      ctx.beginPath(); ctx.arc(x, y, 3.5, 0, 2 * Math.PI);
      ctx.fillStyle = KIND_COLOURS[h.steiner[k + 2]] || "#000"; ctx.fill();
    }
  }

  drawHover(ctx, X, Y) {
    const d = this.drag;
    if (d && d.moved && d.button === 0) {
      ctx.beginPath();
      ctx.moveTo(d.sx, d.sy); ctx.lineTo(d.x, d.y);
      ctx.setLineDash([6, 4]); ctx.lineWidth = 2; ctx.strokeStyle = d.from !== null ? "#1b3a73" : "#7a3fb0"; ctx.stroke(); ctx.setLineDash([]);
    }
    const hv = this.hover;
    if (!hv) return;
    if (hv.vertex !== null) {
      const v = hv.vertex;
      ctx.beginPath(); ctx.arc(X(v), Y(v), 6, 0, 2 * Math.PI);
      ctx.lineWidth = 2; ctx.strokeStyle = "#d11a1a"; ctx.stroke();
    } else if (hv.edge) {
      const [a, b] = hv.edge;
      ctx.beginPath(); ctx.moveTo(X(a), Y(a)); ctx.lineTo(X(b), Y(b));
      ctx.lineWidth = 3; ctx.strokeStyle = "rgba(209, 26, 26, .7)"; ctx.stroke();
    }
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
    return this.send({ op: "refine", method, min_angle: num("min-angle") ?? 0, max_angle: num("max-angle"), max_area: num("max-area"), steps, resume });
  }
}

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
