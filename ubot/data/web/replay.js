// The 3-D replay of a gait with three.js: the robot's boxes over a ground
// grid, the trail of its centre of mass, play / pause / scrub / speed and an
// orbiting camera that follows the robot. Trajectories are decoded only
// when shown (docs/report.md, "Encoding").
var UbotReplay = (function () {
  'use strict';
  var QUAT = 16383 * Math.SQRT2;

  // int16 little-endian samples: COG xyz, then per box centre xyz and the
  // quaternion's smallest three components, stored as 2·code + bit, the bits
  // of the first two naming the dropped largest one (x, y, z, w = 0..3).
  function decode(tr) {
    var bin = atob(tr.data), view = new DataView(new ArrayBuffer(bin.length));
    for (var i = 0; i < bin.length; i++) view.setUint8(i, bin.charCodeAt(i));
    var n = tr.samples, B = tr.boxes, u = tr.unit, k = 0;
    var cog = new Float32Array(3 * n), pos = new Float32Array(3 * n * B), quat = new Float32Array(4 * n * B);
    function next() { var v = view.getInt16(2 * k, true); k++; return v; }
    for (var s = 0; s < n; s++) {
      for (var c = 0; c < 3; c++) cog[3 * s + c] = next() * u;
      for (var b = 0; b < B; b++) {
        var at = s * B + b;
        for (c = 0; c < 3; c++) pos[3 * at + c] = next() * u;
        var v = [0, 0, 0], largest = 0;
        for (c = 0; c < 3; c++) {
          var stored = next(), bit = stored & 1;
          if (c < 2) largest |= bit << c;
          v[c] = (stored >> 1) / QUAT;
        }
        for (var j = 0, m = 0; j < 4; j++) quat[4 * at + j] = j === largest ? 0 : v[m++];
        quat[4 * at + largest] = Math.sqrt(Math.max(0, 1 - v[0] * v[0] - v[1] * v[1] - v[2] * v[2]));
      }
    }
    return { n: n, boxes: B, rate: tr.rate, half: tr.half, ground: tr.ground, cog: cog, pos: pos, quat: quat,
             duration: (n - 1) / tr.rate };
  }

  function boxColour(b, count) {
    return new THREE.Color().setHSL(count > 1 ? 0.66 * b / (count - 1) : 0, 0.75, 0.5);
  }

  function Replay(container, readout) {
    this.container = container;
    this.readout = readout;
    var w = container.clientWidth || 800, h = container.clientHeight || 460;
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.setSize(w, h);
    this.renderer.shadowMap.enabled = true;
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xf4f6f8);
    this.scene.fog = new THREE.Fog(0xf4f6f8, 4, 12);  // the far ground fades instead of ending in an edge
    this.camera = new THREE.PerspectiveCamera(40, w / h, 0.01, 200);
    this.camera.up.set(0, 0, 1);  // the engine's world: z up
    this.controls = new THREE.OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enableDamping = false;
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8890a0, 0.55));
    this.sun = new THREE.DirectionalLight(0xffffff, 0.5);
    this.sun.castShadow = true;
    this.sun.shadow.mapSize.set(1024, 1024);
    this.scene.add(this.sun);
    this.scene.add(this.sun.target);
    this.world = null;
    this.time = 0;
    this.speed = 1;
    this.playing = true;
    var self = this;
    window.addEventListener('resize', function () { self.resize(); });
  }

  Replay.prototype.resize = function () {
    var w = this.container.clientWidth, h = this.container.clientHeight;
    if (!w || !h) return;
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.renderer.setSize(w, h);
    this.render();
  };

  // Builds the scene of one replay: ground and grid around its path, boxes, trail.
  Replay.prototype.show = function (replay) {
    if (this.world) this.scene.remove(this.world);
    var d = replay.decoded || (replay.decoded = decode(replay.trajectory));
    this.data = d;
    this.replay = replay;
    var world = new THREE.Group();
    var lo = [Infinity, Infinity], hi = [-Infinity, -Infinity];
    for (var s = 0; s < d.n; s++)
      for (var c = 0; c < 2; c++) { lo[c] = Math.min(lo[c], d.cog[3 * s + c]); hi[c] = Math.max(hi[c], d.cog[3 * s + c]); }
    var cx = 0.5 * (lo[0] + hi[0]), cy = 0.5 * (lo[1] + hi[1]);
    var size = 2 * Math.ceil(0.5 * Math.max(hi[0] - lo[0], hi[1] - lo[1]) + 4);
    // The grid is a texture on the ground, not lines: a line that crosses the
    // camera's near plane is dropped whole by some WebGL back ends (SwiftShader).
    var ground = new THREE.Mesh(new THREE.PlaneBufferGeometry(size, size),
                                new THREE.MeshLambertMaterial({ map: this.gridTexture(size) }));
    ground.position.set(cx, cy, d.ground);
    ground.receiveShadow = true;
    world.add(ground);
    this.boxes = [];
    var edgeMaterial = new THREE.LineBasicMaterial({ color: 0x222222 });
    for (var b = 0; b < d.boxes; b++) {
      var geo = new THREE.BoxBufferGeometry(2 * d.half[3 * b], 2 * d.half[3 * b + 1], 2 * d.half[3 * b + 2]);
      var mesh = new THREE.Mesh(geo, new THREE.MeshLambertMaterial({ color: boxColour(b, d.boxes) }));
      mesh.castShadow = true;
      mesh.add(new THREE.LineSegments(new THREE.EdgesGeometry(geo), edgeMaterial));
      world.add(mesh);
      this.boxes.push(mesh);
    }
    var trail = new Float32Array(3 * d.n);
    for (s = 0; s < d.n; s++) {
      trail[3 * s] = d.cog[3 * s]; trail[3 * s + 1] = d.cog[3 * s + 1]; trail[3 * s + 2] = d.ground + 0.003;
    }
    var tg = new THREE.BufferGeometry();
    tg.setAttribute('position', new THREE.BufferAttribute(trail, 3));
    this.trail = new THREE.Line(tg, new THREE.LineBasicMaterial({ color: 0xc01010 }));
    world.add(this.trail);
    this.scene.add(world);
    this.world = world;
    // Camera above the start, looking at the COG from a distance that fits the robot's length.
    var c0 = new THREE.Vector3(d.cog[0], d.cog[1], d.cog[2]), length = 0;
    for (b = 0; b < d.boxes; b++)
      length = Math.max(length, Math.hypot(d.pos[3 * b] - c0.x, d.pos[3 * b + 1] - c0.y));
    var k = Math.max(0.4, Math.min(3, (length + 0.3) / 0.95));  // about 1 for worm-8
    this.controls.target.copy(c0);
    this.camera.position.set(c0.x - 0.9 * k, c0.y - 1.3 * k, c0.z + 0.9 * k);
    this.controls.update();
    this.follow = c0.clone();
    this.setTime(0);
  };

  // One metre of ground per tile: lines every 0.25 m, darker on the metre.
  Replay.prototype.gridTexture = function (size) {
    var px = 256, canvas = document.createElement('canvas');
    canvas.width = canvas.height = px;
    var g = canvas.getContext('2d');
    g.fillStyle = '#e9e7e1';
    g.fillRect(0, 0, px, px);
    for (var i = 0; i < 4; i++) {
      g.fillStyle = i === 0 ? '#8c8c8c' : '#bdbbb5';
      var w = i === 0 ? 4 : 2, at = i * px / 4;
      g.fillRect(at, 0, w, px);
      g.fillRect(0, at, px, w);
    }
    var tex = new THREE.CanvasTexture(canvas);
    tex.wrapS = tex.wrapT = THREE.RepeatWrapping;
    tex.repeat.set(size, size);
    tex.anisotropy = this.renderer.capabilities.getMaxAnisotropy();
    return tex;
  };

  // Poses of sample floor(t·rate), the trail up to it, the camera moved with the COG.
  Replay.prototype.setTime = function (t) {
    var d = this.data;
    this.time = Math.max(0, Math.min(t, d.duration));
    var s = Math.min(d.n - 1, Math.round(this.time * d.rate));
    for (var b = 0; b < d.boxes; b++) {
      var at = s * d.boxes + b, m = this.boxes[b];
      m.position.set(d.pos[3 * at], d.pos[3 * at + 1], d.pos[3 * at + 2]);
      m.quaternion.set(d.quat[4 * at], d.quat[4 * at + 1], d.quat[4 * at + 2], d.quat[4 * at + 3]);
    }
    this.trail.geometry.setDrawRange(0, s + 1);
    var cog = new THREE.Vector3(d.cog[3 * s], d.cog[3 * s + 1], d.cog[3 * s + 2]);
    var shift = cog.clone().sub(this.follow);
    this.camera.position.add(shift);
    this.controls.target.add(shift);
    this.follow = cog;
    this.sun.position.set(cog.x + 1, cog.y - 0.6, cog.z + 3);
    this.sun.target.position.copy(cog);
    var dx = d.cog[3 * s] - d.cog[0], dy = d.cog[3 * s + 1] - d.cog[1];
    this.readout.textContent = 't = ' + this.time.toFixed(2) + ' s of ' + d.duration.toFixed(2) + ' s   distance ' +
        Math.hypot(dx, dy).toFixed(3) + ' m' + (this.replay.distance !== null ? '   (final ' +
        this.replay.distance.toFixed(3) + ' m)' : '');
    this.sample = s;
    if (this.onTime) this.onTime(this.time, d.duration);
    this.render();
  };

  Replay.prototype.render = function () {
    this.controls.update();
    this.renderer.render(this.scene, this.camera);
  };

  // Advances with the clock while playing, looping at the end.
  Replay.prototype.start = function () {
    var self = this, last = null;
    this.controls.addEventListener('change', function () { if (!self.playing) self.renderer.render(self.scene, self.camera); });
    function frame(now) {
      // Paused, nothing moves: the camera's own changes redraw (below).
      if (last !== null && self.playing) {
        var t = self.time + self.speed * (now - last) / 1000;
        self.setTime(t > self.data.duration ? 0 : t);
      }
      last = now;
      requestAnimationFrame(frame);
    }
    requestAnimationFrame(frame);
  };

  // The page's controls: gait picker, play / pause, scrub, speed. The hash
  // "#replay=I&t=T" opens replay I paused at T s (for screenshots).
  function attach(replays) {
    var view = document.getElementById('replay-view');
    var player = new Replay(view, document.getElementById('replay-readout'));
    var pick = document.getElementById('replay-pick'), play = document.getElementById('replay-play');
    var scrub = document.getElementById('replay-scrub'), speed = document.getElementById('replay-speed');
    replays.forEach(function (r, i) {
      var o = document.createElement('option');
      o.value = i;
      o.textContent = r.title + (r.distance !== null ? ': ' + r.distance.toFixed(3) + ' m' : '') +
          (r.pattern ? ' (' + r.pattern + ')' : '');
      pick.appendChild(o);
    });
    if (replays.length < 2) document.getElementById('replay-pick-label').style.display = 'none';
    var hash = {};
    location.hash.replace(/^#/, '').split('&').forEach(function (kv) {
      var p = kv.split('=');
      if (p.length === 2) hash[p[0]] = parseFloat(p[1]);
    });
    var first = 0;
    replays.forEach(function (r, i) { if (r.distance > replays[first].distance) first = i; });
    if (hash.replay >= 0 && hash.replay < replays.length) first = Math.floor(hash.replay);
    pick.value = first;
    player.onTime = function (t, duration) { scrub.value = Math.round(1000 * t / duration); };
    player.show(replays[first]);
    if (hash.t >= 0) { player.playing = false; player.setTime(hash.t); }
    play.textContent = player.playing ? 'pause' : 'play';
    pick.addEventListener('change', function () { player.show(replays[+pick.value]); });
    play.addEventListener('click', function () {
      player.playing = !player.playing;
      play.textContent = player.playing ? 'pause' : 'play';
    });
    scrub.addEventListener('input', function () {
      player.playing = false;
      play.textContent = 'play';
      player.setTime(scrub.value / 1000 * player.data.duration);
    });
    speed.addEventListener('change', function () { player.speed = parseFloat(speed.value); });
    player.start();
    return player;
  }

  return { attach: attach, decode: decode };
})();

// Marks the page drawn: data-ready, the time since navigation began
// (data-draw-ms), and where each drawn area is (data-areas, CSS pixels, for
// the browser test's blank check).
function ubotMarkReady(ids) {
  var areas = {};
  ids.forEach(function (id) {
    var r = document.getElementById(id).getBoundingClientRect();
    areas[id] = [Math.round(r.left + window.scrollX), Math.round(r.top + window.scrollY), Math.round(r.width),
                 Math.round(r.height)];
  });
  document.body.setAttribute('data-areas', JSON.stringify(areas));
  document.body.setAttribute('data-draw-ms', Math.round(performance.now()));
  document.body.setAttribute('data-ready', 'true');
}
