// Mesh viewers of the polycmc report, over the globals THREE and PolycmcOrbitControls (the
// vendored three.js, inlined before this script). Each viewer element (class viewer) carries its mesh as
// base64 little-endian arrays (layout in its JSON meta, see report/viewer/mod.rs). One WebGL
// renderer serves every viewer of the page (browsers cap live WebGL contexts at ~16): a viewer
// renders its scene with it and copies the frame into its own 2D canvas. Viewers build their
// geometry when first scrolled into view. With `?selftest` in the URL every viewer is built at
// once, checked (pixels drawn, scalar switch and mode animation change the picture) and the
// results written to its data attributes, for the browser test.
(function () {
  'use strict';
  var W = 640, H = 480;
  var BACKGROUND = [255, 255, 255];
  var SELFTEST = /[?&]selftest(&|$)/.test(location.search);
  // Colour maps as sRGB control points, interpolated linearly: viridis (sequential) and
  // Moreland's cool-warm (diverging, white at 0).
  var VIRIDIS = [[68, 1, 84], [72, 40, 120], [62, 74, 137], [49, 104, 142], [38, 130, 142],
    [31, 158, 137], [53, 183, 121], [109, 205, 89], [180, 222, 44], [253, 231, 37]];
  var COOLWARM = [[59, 76, 192], [98, 130, 234], [141, 176, 254], [184, 208, 249], [221, 221, 221],
    [245, 196, 173], [244, 154, 123], [222, 96, 77], [180, 4, 38]];

  function colourAt(map, u) {
    u = Math.min(1, Math.max(0, u)) * (map.length - 1);
    var i = Math.min(map.length - 2, Math.floor(u)), f = u - i;
    return [0, 1, 2].map(function (k) { return (map[i][k] + f * (map[i + 1][k] - map[i][k])) / 255; });
  }

  function fmt(x) {
    if (x === 0) return '0';
    var a = Math.abs(x);
    return (a >= 1e4 || a < 1e-3) ? x.toExponential(2) : x.toPrecision(3);
  }

  function decode(text) {
    var s = atob(text.trim()), u = new Uint8Array(s.length);
    for (var i = 0; i < s.length; i++) u[i] = s.charCodeAt(i);
    return u.buffer;
  }

  function el(tag, attrs, parent, text) {
    var e = document.createElement(tag);
    Object.keys(attrs || {}).forEach(function (k) { e.setAttribute(k, attrs[k]); });
    if (text !== undefined) e.textContent = text;
    if (parent) parent.appendChild(e);
    return e;
  }

  var shared = null; // { renderer } or { error }
  function renderer() {
    if (shared) return shared;
    var canvas = document.createElement('canvas');
    var attrs = { antialias: true, preserveDrawingBuffer: true };
    var gl = canvas.getContext('webgl2', attrs) || canvas.getContext('webgl', attrs);
    if (!gl) {
      shared = { error: 'WebGL is not available in this browser, so the mesh cannot be drawn.' };
      return shared;
    }
    var r = new THREE.WebGLRenderer({ canvas: canvas, context: gl, antialias: true, preserveDrawingBuffer: true });
    r.setPixelRatio(1);
    r.setSize(W, H, false);
    r.setClearColor(new THREE.Color(BACKGROUND[0] / 255, BACKGROUND[1] / 255, BACKGROUND[2] / 255), 1);
    shared = { renderer: r };
    return shared;
  }

  function Viewer(root) {
    this.root = root;
    this.meta = JSON.parse(root.querySelector('.viewer-meta').textContent);
    this.built = false;
    this.phase = 0;
    this.playing = false;
    this.canvas = el('canvas', { width: W, height: H, style: 'width:' + W + 'px;height:' + H + 'px;background:#fff' });
    root.appendChild(this.canvas);
    this.status = el('div', { 'class': 'viewer-status' }, root, 'scroll here to draw the mesh');
    this.controlsBar();
  }

  Viewer.prototype.controlsBar = function () {
    var self = this, L = this.meta.layout;
    var bar = el('div', { 'class': 'viewer-bar' }, this.root);
    var label = function (t) { return el('label', {}, bar, t); };
    label('colour ');
    this.scalarSelect = el('select', { 'class': 'viewer-scalar' }, bar);
    el('option', { value: '-1' }, this.scalarSelect, 'none');
    L.scalars.forEach(function (s, i) { el('option', { value: String(i) }, self.scalarSelect, s.name); });
    this.scalarSelect.value = L.scalars.length ? '0' : '-1';
    this.scalarSelect.onchange = function () { self.recolour(); self.draw(); };
    var check = function (name, on, f) {
      var l = label(''), c = el('input', { type: 'checkbox' }, l);
      c.checked = on;
      l.appendChild(document.createTextNode(' ' + name));
      c.onchange = function () { f(c.checked); self.draw(); };
      return c;
    };
    this.wireCheck = check('wireframe', false, function (on) { if (self.built) self.wire.visible = on; });
    this.boundaryCheck = check('boundary', L.boundary_edges > 0, function (on) { if (self.built) self.boundary.visible = on; });
    if (L.vectors.length) {
      label('arrows ');
      this.arrowSelect = el('select', { 'class': 'viewer-arrows' }, bar);
      el('option', { value: '-1' }, this.arrowSelect, 'none');
      L.vectors.forEach(function (v, i) { el('option', { value: String(i) }, self.arrowSelect, v.name); });
      this.arrowSelect.onchange = function () { self.updateArrows(); self.draw(); };
      label('animate ');
      this.modeSelect = el('select', { 'class': 'viewer-mode' }, bar);
      L.vectors.forEach(function (v, i) { el('option', { value: String(i) }, self.modeSelect, v.name); });
      this.modeSelect.onchange = function () { self.setPhase(self.phase); };
      this.playCheck = check('play', false, function (on) { self.play(on); });
      label('amplitude ');
      this.amplitude = el('input', { type: 'range', min: '0', max: '0.3', step: '0.005', value: '0.1', 'class': 'viewer-amplitude' }, bar);
      this.amplitude.oninput = function () { self.setPhase(self.phase); };
    }
    var reset = el('button', { type: 'button' }, bar, 'reset view');
    reset.onclick = function () { if (self.built) { self.controls.reset(); self.draw(); } };
    this.legend = el('div', { 'class': 'viewer-legend' }, this.root);
  };

  Viewer.prototype.build = function () {
    if (this.built) return;
    var ctx = renderer();
    if (ctx.error) throw new Error(ctx.error);
    var L = this.meta.layout, n = L.vertices, f = L.faces;
    var buf = decode(this.root.querySelector('.viewer-data').textContent);
    var off = 0;
    var take = function (Type, len) { var a = new Type(buf, off, len); off += 4 * len; return a; };
    this.rest = take(Float32Array, 3 * n);
    var index = take(Uint32Array, 3 * f);
    var boundary = take(Uint32Array, 2 * L.boundary_edges);
    this.scalars = L.scalars.map(function () { return take(Float32Array, n); });
    this.vectors = L.vectors.map(function () { return take(Float32Array, 3 * n); });
    if (off !== buf.byteLength) throw new Error('embedded data has ' + buf.byteLength + ' bytes, the layout ' + off);
    this.scene = new THREE.Scene();
    var geometry = new THREE.BufferGeometry();
    this.position = new THREE.BufferAttribute(new Float32Array(this.rest), 3);
    geometry.setAttribute('position', this.position);
    geometry.setAttribute('color', new THREE.BufferAttribute(new Float32Array(3 * n), 3));
    geometry.setIndex(new THREE.BufferAttribute(index, 1));
    geometry.computeVertexNormals();
    geometry.computeBoundingSphere();
    this.geometry = geometry;
    var material = new THREE.MeshPhongMaterial({
      vertexColors: true, side: THREE.DoubleSide, shininess: 30,
      polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1
    });
    this.scene.add(new THREE.Mesh(geometry, material));
    this.wire = new THREE.Mesh(geometry, new THREE.MeshBasicMaterial({ color: 0x202020, wireframe: true, transparent: true, opacity: 0.35 }));
    this.wire.visible = this.wireCheck.checked;
    this.scene.add(this.wire);
    var bg = new THREE.BufferGeometry();
    bg.setAttribute('position', this.position);
    bg.setIndex(new THREE.BufferAttribute(boundary, 1));
    this.boundary = new THREE.LineSegments(bg, new THREE.LineBasicMaterial({ color: 0x000000 }));
    this.boundary.visible = this.boundaryCheck.checked;
    this.scene.add(this.boundary);
    this.arrows = new THREE.LineSegments(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: 0x111111 }));
    this.scene.add(this.arrows);
    var sphere = geometry.boundingSphere;
    this.radius = Math.max(sphere.radius, 1e-12);
    this.camera = new THREE.PerspectiveCamera(35, W / H, this.radius / 100, this.radius * 100);
    var dist = this.radius / Math.sin(THREE.MathUtils.degToRad(35 / 2));
    this.camera.position.copy(sphere.center).add(new THREE.Vector3(0.6, -0.8, 0.7).normalize().multiplyScalar(dist));
    this.camera.up.set(0, 0, 1);
    this.camera.lookAt(sphere.center);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x404040, 1.2));
    var light = new THREE.DirectionalLight(0xffffff, 1.5);
    light.position.set(1, 1, 2);
    this.camera.add(light);
    this.scene.add(this.camera);
    this.controls = new PolycmcOrbitControls(this.camera, this.canvas);
    this.controls.target.copy(sphere.center);
    this.controls.update();
    this.controls.saveState();
    var self = this;
    this.controls.addEventListener('change', function () { self.draw(); });
    this.built = true;
    this.recolour();
    this.updateArrows();
    this.status.textContent = n + ' vertices, ' + f + ' faces' +
      (n !== this.meta.file_vertices || f !== this.meta.file_faces ? ' (decimated)' : '');
    this.root.dataset.vertices = String(n);
    this.root.dataset.faces = String(f);
    this.draw();
    this.root.dataset.state = 'drawn';
  };

  // Vertex colours from the selected scalar; the legend shows map and range.
  Viewer.prototype.recolour = function () {
    if (!this.built) return;
    var k = Number(this.scalarSelect.value), colours = this.geometry.getAttribute('color');
    var c = new THREE.Color(), n = this.meta.layout.vertices;
    this.legend.textContent = '';
    if (k < 0) {
      c.setRGB(0.78, 0.80, 0.86, THREE.SRGBColorSpace);
      for (var i = 0; i < n; i++) colours.setXYZ(i, c.r, c.g, c.b);
      colours.needsUpdate = true;
      return;
    }
    var s = this.meta.layout.scalars[k], v = this.scalars[k];
    var diverging = s.min < 0 && s.max > 0;
    var lo = s.min, hi = s.max;
    if (diverging) { hi = Math.max(-s.min, s.max); lo = -hi; }
    var map = diverging ? COOLWARM : VIRIDIS, span = hi > lo ? hi - lo : 1;
    for (var j = 0; j < n; j++) {
      var rgb = colourAt(map, (v[j] - lo) / span);
      c.setRGB(rgb[0], rgb[1], rgb[2], THREE.SRGBColorSpace);
      colours.setXYZ(j, c.r, c.g, c.b);
    }
    colours.needsUpdate = true;
    this.colourBar(s.name, lo, hi, map, diverging, s);
  };

  Viewer.prototype.colourBar = function (name, lo, hi, map, diverging, s) {
    var box = el('div', { style: 'display:flex;align-items:center;gap:.5em;margin-top:4px' }, this.legend);
    el('span', { style: 'font-weight:bold' }, box, name);
    el('span', {}, box, fmt(lo));
    var bar = el('canvas', { width: 300, height: 16, 'class': 'viewer-colourbar', style: 'border:1px solid #888' }, box);
    var g = bar.getContext('2d');
    for (var x = 0; x < 300; x++) {
      var rgb = colourAt(map, x / 299);
      g.fillStyle = 'rgb(' + rgb.map(function (t) { return Math.round(255 * t); }).join(',') + ')';
      g.fillRect(x, 0, 1, 16);
    }
    if (diverging) { g.fillStyle = '#000'; g.fillRect(149, 0, 2, 16); }
    el('span', {}, box, fmt(hi));
    el('span', { style: 'color:#555' }, box, diverging
      ? '(diverging, 0 at the centre mark; values ' + fmt(s.min) + ' … ' + fmt(s.max) + ')'
      : '(values ' + fmt(s.min) + ' … ' + fmt(s.max) + ')');
  };

  // Arrow glyphs of the selected vector field at every stride-th vertex (at most max_arrows),
  // the longest arrow arrow_fraction of the bounding-box diagonal, at the current positions.
  Viewer.prototype.updateArrows = function () {
    if (!this.built) return;
    var k = this.arrowSelect ? Number(this.arrowSelect.value) : -1;
    this.arrows.visible = k >= 0;
    if (k < 0) return;
    var v = this.vectors[k], p = this.position.array, n = this.meta.layout.vertices;
    var longest = this.meta.layout.vectors[k].max_length;
    var scale = longest > 0 ? this.meta.arrow_fraction * 2 * this.radius / longest : 0;
    var stride = Math.max(1, Math.ceil(n / this.meta.max_arrows)), out = [];
    var a = new THREE.Vector3(), d = new THREE.Vector3(), side = new THREE.Vector3(), tip = new THREE.Vector3();
    for (var i = 0; i < n; i += stride) {
      d.set(v[3 * i], v[3 * i + 1], v[3 * i + 2]).multiplyScalar(scale);
      if (d.lengthSq() === 0) continue;
      a.set(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
      tip.copy(a).add(d);
      side.set(1, 0, 0).cross(d);
      if (side.lengthSq() < 1e-12 * d.lengthSq()) side.set(0, 1, 0).cross(d);
      side.setLength(0.12 * d.length());
      out.push(a.x, a.y, a.z, tip.x, tip.y, tip.z);
      [1, -1].forEach(function (sgn) {
        var b = tip.clone().addScaledVector(d, -0.3).addScaledVector(side, sgn);
        out.push(tip.x, tip.y, tip.z, b.x, b.y, b.z);
      });
    }
    this.arrows.geometry.setAttribute('position', new THREE.Float32BufferAttribute(out, 3));
  };

  // The surface at phase s of the animation: x + t·v, t = A sin(2πs), A the amplitude slider
  // times the bounding-box diagonal over the field's largest length.
  Viewer.prototype.setPhase = function (s) {
    this.phase = s;
    if (!this.built || !this.modeSelect) return;
    var k = Number(this.modeSelect.value), v = this.vectors[k], p = this.position.array;
    var longest = this.meta.layout.vectors[k].max_length;
    var A = longest > 0 ? Number(this.amplitude.value) * 2 * this.radius / longest : 0;
    var t = A * Math.sin(2 * Math.PI * s);
    for (var i = 0; i < p.length; i++) p[i] = this.rest[i] + t * v[i];
    this.position.needsUpdate = true;
    this.geometry.computeVertexNormals();
    this.updateArrows();
    this.draw();
  };

  Viewer.prototype.play = function (on) {
    var self = this;
    this.playing = on;
    if (!on) { this.setPhase(0); return; }
    var start = performance.now() - this.phase * 2000;
    var step = function (now) {
      if (!self.playing) return;
      self.setPhase(((now - start) / 2000) % 1);
      requestAnimationFrame(step);
    };
    requestAnimationFrame(step);
  };

  Viewer.prototype.draw = function () {
    if (!this.built) return;
    var r = shared.renderer;
    r.render(this.scene, this.camera);
    // The self-test reads pixels back repeatedly: a CPU-backed canvas is the fast one for that.
    var g = this.canvas.getContext('2d', { willReadFrequently: SELFTEST });
    g.drawImage(r.domElement, 0, 0);
  };

  // Non-background pixel count and an FNV-1a hash of the viewer's canvas.
  Viewer.prototype.pixels = function () {
    var d = this.canvas.getContext('2d').getImageData(0, 0, W, H).data, nonbg = 0, h = 2166136261;
    for (var i = 0; i < d.length; i += 4) {
      if (d[i] !== BACKGROUND[0] || d[i + 1] !== BACKGROUND[1] || d[i + 2] !== BACKGROUND[2]) nonbg++;
      h = Math.imul(h ^ (d[i] | d[i + 1] << 8 | d[i + 2] << 16), 16777619) >>> 0;
    }
    return { nonbg: nonbg, hash: h };
  };

  Viewer.prototype.selftest = function () {
    var ds = this.root.dataset, first = this.pixels();
    ds.pixelsNonbg = String(first.nonbg);
    ds.screenshot = this.canvas.toDataURL('image/png');
    if (this.meta.layout.scalars.length >= 2) {
      this.scalarSelect.value = '1'; this.recolour(); this.draw();
      ds.scalarSwitch = this.pixels().hash !== first.hash ? 'changed' : 'same';
      this.scalarSelect.value = '0'; this.recolour(); this.draw();
    }
    if (this.modeSelect) {
      this.setPhase(0.25);
      var a = this.pixels().hash;
      ds.screenshotAnimated = this.canvas.toDataURL('image/png');
      this.setPhase(0.75);
      ds.animation = this.pixels().hash !== a ? 'changed' : 'same';
      this.setPhase(0);
    }
  };

  function fail(root, e) {
    root.dataset.state = 'error';
    var p = root.querySelector('.viewer-error') || el('p', { 'class': 'viewer-error' }, root);
    p.textContent = 'cannot show this mesh: ' + (e && e.message ? e.message : String(e));
  }

  function start() {
    var viewers = [];
    document.querySelectorAll('.viewer[data-state="pending"]').forEach(function (root) {
      try { viewers.push(new Viewer(root)); } catch (e) { fail(root, e); }
    });
    var build = function (v) { try { v.build(); return true; } catch (e) { fail(v.root, e); return false; } };
    if (SELFTEST) {
      viewers.forEach(function (v) { if (build(v)) { try { v.selftest(); } catch (e) { fail(v.root, e); } } });
      document.body.dataset.viewersChecked = String(viewers.length);
      return;
    }
    if (!('IntersectionObserver' in window)) { viewers.forEach(build); return; }
    var io = new IntersectionObserver(function (entries) {
      entries.forEach(function (en) {
        if (!en.isIntersecting) return;
        var v = viewers.find(function (x) { return x.canvas === en.target; });
        io.unobserve(en.target);
        if (v) build(v);
      });
    }, { rootMargin: '200px' });
    viewers.forEach(function (v) { io.observe(v.canvas); });
  }

  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start);
  else start();
})();
