// petal's interactive page: how a pane draws its mesh. Loaded before
// app.js, whose Pane class takes these methods (Object.assign onto its
// prototype); the constants are shared by both scripts.
"use strict";

const CONSTRAINED = 0b111, OUTSIDE = 1 << 3, BAD = 1 << 4, HULL0 = 1 << 5, HULL1 = 1 << 6, HULL2 = 1 << 7;
const KIND_COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#7f7f7f"];
// Kind 6, a removed point, is drawn as a ring where it was.
const REMOVED_KIND = 6;
const KIND_NAMES = ["segment", "circumcentre", "off-centre", "Voronoi edge", "sink", "relocated", "removed"];
const HIGHLIGHT_MS = 1400;
// Sub-pixel triangles' colours as little-endian RGBA words: the fills
// mixed with the edge colour (#6d7f95), as a dense mesh looks.
const rgba = (r, g, b) => ((255 << 24) | (b << 16) | (g << 8) | r) >>> 0;
const RASTER_DOMAIN = rgba(0xab, 0xb8, 0xc6), RASTER_OUTSIDE = rgba(0xad, 0xb3, 0xbc), RASTER_BAD = rgba(0xb1, 0x91, 0x9c);

const Drawing = {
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
  },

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
  },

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
  },

  recordFrame(started, quick) {
    const ms = performance.now() - started;
    this.stats.lastDrawMs = ms;
    this.stats.frames.push({ ms, quick });
    if (this.stats.frames.length > 500) this.stats.frames.shift();
  },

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
  },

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
      const kind = h.steiner[k + 2];
      ctx.beginPath(); ctx.arc(x, y, 3.5, 0, 2 * Math.PI);
      if (kind === REMOVED_KIND) {
        ctx.lineWidth = 1.5; ctx.strokeStyle = KIND_COLOURS[kind]; ctx.stroke();
      } else {
        ctx.fillStyle = KIND_COLOURS[kind] || "#000"; ctx.fill();
      }
    }
  },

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
  },
};
