// retarget view: the page's program. Decodes the clips (see PackedChannels), computes joint positions with
// the project's forward kinematics (org.retarget.skeleton.ForwardKinematics, same conventions and order of
// operations: position channels replace the OFFSET component they name), and draws them with three.js.
(function () {
  'use strict';
  var started = performance.now();
  var DEGREE = Math.PI / 180;
  var POWERS_OF_TEN = [];
  for (var p = 0, x = 1; p <= 22; p++, x *= 10) {
    POWERS_OF_TEN.push(x);
  }
  var data = JSON.parse(document.getElementById('viewer-data').textContent);
  var params = new URLSearchParams(window.location.search);

  // ---- decoding ---------------------------------------------------------------------------------------
  function base64Bytes(text) {
    var binary = atob(text);
    var bytes = new Uint8Array(binary.length);
    for (var i = 0; i < binary.length; i++) {
      bytes[i] = binary.charCodeAt(i);
    }
    return bytes;
  }

  /** Per channel a column over all frames: the integers k (value = k / 10^d) or, for d = -1, the values. */
  function decodeColumns(clip, bytes) {
    var frames = clip.frames;
    var view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    var pos = 0;
    var columns = [];
    for (var c = 0; c < clip.decimals.length; c++) {
      var column = new Float64Array(frames);
      if (clip.decimals[c] < 0) {
        for (var t = 0; t < frames; t++, pos += 8) {
          column[t] = view.getFloat64(pos, true);
        }
        columns.push(column);
        continue;
      }
      var k1 = 0, k2 = 0, small = true;
      for (var t = 0; t < frames; t++) {
        var z = 0, weight = 1, b;
        do {
          b = bytes[pos++];
          z += (b & 0x7f) * weight;
          weight *= 128;
        } while (b & 0x80);
        var k = (z % 2 === 0 ? z / 2 : -(z + 1) / 2) + 2 * k1 - k2;
        column[t] = k;
        small = small && k >= -2147483648 && k <= 2147483647;
        k2 = k1;
        k1 = k;
      }
      columns.push(small ? Int32Array.from(column) : column);
    }
    if (pos !== bytes.length) {
      throw new Error(clip.file + ': ' + (bytes.length - pos) + ' bytes left over after the channels');
    }
    return columns;
  }

  function frameRow(clip, t, row) {
    for (var c = 0; c < row.length; c++) {
      var d = clip.decimals[c];
      var v = clip.columns[c][t];
      row[c] = d < 0 ? v : clip.channelKinds[c] >= 3 ? (v / POWERS_OF_TEN[d]) * DEGREE : v / POWERS_OF_TEN[d];
    }
    return row;
  }

  // ---- forward kinematics, as org.retarget.skeleton.ForwardKinematics ---------------------------------
  function rotateRight(m, axis, angle) {
    var c = Math.cos(angle);
    var s = Math.sin(angle);
    var i = axis === 0 ? 1 : axis === 1 ? 2 : 0;
    var j = axis === 0 ? 2 : axis === 1 ? 0 : 1;
    for (var r = 0; r < 9; r += 3) {
      var a = m[r + i];
      var b = m[r + j];
      m[r + i] = a * c + b * s;
      m[r + j] = -a * s + b * c;
    }
  }

  /** World positions of frame t of clip into clip.x (three per vertex). */
  function computeFrame(clip, t) {
    var row = frameRow(clip, t, clip.row);
    var x = clip.x, g = clip.g, m = clip.local, off = clip.offsets;
    for (var v = 0; v < clip.names.length; v++) {
      var p = clip.parents[v];
      var tx = off[3 * v], ty = off[3 * v + 1], tz = off[3 * v + 2];
      var start = clip.channelStarts[v], end = start + clip.channelCounts[v];
      for (var c = start; c < end; c++) {
        var kind = clip.channelKinds[c];
        if (kind === 0) {
          tx = row[c];
        } else if (kind === 1) {
          ty = row[c];
        } else if (kind === 2) {
          tz = row[c];
        }
      }
      m[0] = 1; m[1] = 0; m[2] = 0;
      m[3] = 0; m[4] = 1; m[5] = 0;
      m[6] = 0; m[7] = 0; m[8] = 1;
      for (var c = start; c < end; c++) {
        if (clip.channelKinds[c] >= 3) {
          rotateRight(m, clip.channelKinds[c] - 3, row[c]);
        }
      }
      var r = 9 * v;
      if (p < 0) {
        x[3 * v] = tx;
        x[3 * v + 1] = ty;
        x[3 * v + 2] = tz;
        for (var i = 0; i < 9; i++) {
          g[r + i] = m[i];
        }
      } else {
        var q = 9 * p;
        x[3 * v] = x[3 * p] + g[q] * tx + g[q + 1] * ty + g[q + 2] * tz;
        x[3 * v + 1] = x[3 * p + 1] + g[q + 3] * tx + g[q + 4] * ty + g[q + 5] * tz;
        x[3 * v + 2] = x[3 * p + 2] + g[q + 6] * tx + g[q + 7] * ty + g[q + 8] * tz;
        for (var i = 0; i < 9; i += 3) {
          var a0 = g[q + i], a1 = g[q + i + 1], a2 = g[q + i + 2];
          g[r + i] = a0 * m[0] + a1 * m[3] + a2 * m[6];
          g[r + i + 1] = a0 * m[1] + a1 * m[4] + a2 * m[7];
          g[r + i + 2] = a0 * m[2] + a1 * m[5] + a2 * m[8];
        }
      }
    }
    clip.computed = t;
    return x;
  }

  // ---- the clips and the timeline -------------------------------------------------------------------
  var clips = data.clips.map(function (clip, i) {
    clip.columns = decodeColumns(clip, base64Bytes(document.getElementById('clip-data-' + i).textContent));
    var n = clip.names.length;
    clip.row = new Float64Array(clip.decimals.length);
    clip.x = new Float64Array(3 * n);
    clip.g = new Float64Array(9 * n);
    clip.local = new Float64Array(9);
    clip.computed = -1;
    clip.planted = clip.feet.map(function (foot) {
      var marks = new Uint8Array(clip.frames);
      for (var r = 0; r < foot.runs.length; r += 2) {
        marks.fill(1, foot.runs[r], foot.runs[r + 1] + 1);
      }
      return marks;
    });
    return clip;
  });
  var decodeMs = performance.now() - started;
  var first = clips[0];
  var frameTime = first.frameTime;

  /** The frame clip i shows at timeline frame n: the same time, its last frame past its end. */
  function clipFrame(i, n) {
    var clip = clips[i];
    var f = clip.frameTime === frameTime || !(clip.frameTime > 0) ? n : Math.round(n * frameTime / clip.frameTime);
    return Math.min(f, clip.frames - 1);
  }
  var timelineFrames = 0;
  clips.forEach(function (clip) {
    var last = clip.frameTime === frameTime || !(clip.frameTime > 0) ? clip.frames - 1
      : Math.round((clip.frames - 1) * clip.frameTime / frameTime);
    timelineFrames = Math.max(timelineFrames, last + 1);
  });

  function positionsAt(n) {
    return clips.map(function (clip, i) {
      var f = clipFrame(i, n);
      var x = computeFrame(clip, f);
      var joints = {};
      for (var v = 0; v < clip.names.length; v++) {
        if (!Object.prototype.hasOwnProperty.call(joints, clip.names[v])) { // a repeated name: its first vertex
          joints[clip.names[v]] = [x[3 * v], x[3 * v + 1], x[3 * v + 2]];
        }
      }
      return { file: clip.file, frame: f, joints: joints };
    });
  }

  // ---- check mode: positions first, so they are there even where WebGL is not ----------------------
  var check = params.get('check');
  var frame = 0;
  if (check !== null) {
    var n = Number(check);
    if (!(Number.isInteger(n) && n >= 0 && n < timelineFrames)) {
      console.error('check=' + check + ': expected a frame number from 0 to ' + (timelineFrames - 1));
    } else {
      frame = n;
      document.getElementById('positions').textContent = JSON.stringify({ clips: positionsAt(n) });
    }
    document.getElementById('positions').hidden = false;
    document.getElementById('errors').hidden = false;
    document.getElementById('timing').hidden = false;
  } else if (params.get('frame') !== null) {
    frame = Math.max(0, Math.min(timelineFrames - 1, Math.round(Number(params.get('frame'))) || 0));
  }

  // ---- drawing ---------------------------------------------------------------------------------------
  var canvas = document.getElementById('canvas');
  var stage = document.getElementById('stage');
  var renderer = null;
  try {
    renderer = new THREE.WebGLRenderer({ canvas: canvas, antialias: true });
  } catch (e) {
    document.getElementById('message').textContent = 'This browser cannot draw with WebGL: ' + e.message;
    console.error('WebGL is not available: ' + e.message);
  }
  var size = first.height > 0 ? first.height : 1;
  var contactColour = new THREE.Color(data.contactColour);
  var plantedColour = new THREE.Color('#f2a900');
  var up = data.up;

  /** Display coordinates (three.js, y up, floor at 0, the clip centred and at the first clip's size). */
  function display(clip, x, v, out) {
    var k = clip.unit, c = clip.centre;
    var a = k * (x[3 * v] - c[0]);
    if (up === 1) {
      out.set(a, k * (x[3 * v + 1] - c[1]), k * (x[3 * v + 2] - c[2]));
    } else {
      out.set(a, k * (x[3 * v + 2] - c[2]), -k * (x[3 * v + 1] - c[1]));
    }
    return out;
  }

  var sphere = new THREE.SphereGeometry(1, 14, 10);
  var cylinder = new THREE.CylinderGeometry(1, 1, 1, 10, 1);
  var disc = new THREE.CircleGeometry(1, 24);
  disc.rotateX(-Math.PI / 2);
  var jointRadius = 0.014 * size, boneRadius = 0.0075 * size;

  function makeFigure(clip, scene) {
    var colour = new THREE.Color(clip.colour);
    var n = clip.names.length;
    var figure = {
      clip: clip,
      joints: new THREE.InstancedMesh(sphere, new THREE.MeshLambertMaterial({ color: colour }), n),
      bones: new THREE.InstancedMesh(cylinder, new THREE.MeshLambertMaterial({ color: colour }), n),
      feet: new THREE.InstancedMesh(disc, new THREE.MeshBasicMaterial({ color: plantedColour, transparent: true,
        opacity: 0.75, depthWrite: false }), Math.max(1, clip.feet.length)),
      contacts: [],
      notes: []
    };
    figure.joints.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
    figure.bones.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
    figure.feet.renderOrder = 1;
    figure.joints.frustumCulled = figure.bones.frustumCulled = figure.feet.frustumCulled = false;
    var endSite = new THREE.Color(colour).lerp(new THREE.Color('#ffffff'), 0.55);
    var joint = new THREE.Color(colour).multiplyScalar(0.7);
    for (var v = 0; v < n; v++) {
      figure.joints.setColorAt(v, clip.endSites[v] ? endSite : joint);
    }
    scene.add(figure.joints, figure.bones, figure.feet);
    for (var c = 0; c < 4; c++) {
      var geometry = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3()]);
      var solid = new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: contactColour }));
      var dashed = new THREE.Line(geometry.clone(), new THREE.LineDashedMaterial({ color: contactColour,
        dashSize: 0.02 * size, gapSize: 0.016 * size }));
      var rings = [0, 1].map(function () {
        var ring = new THREE.Mesh(sphere, new THREE.MeshBasicMaterial({ color: contactColour, wireframe: true,
          transparent: true, opacity: 0.4 }));
        ring.scale.setScalar(jointRadius * 1.9);
        return ring;
      });
      solid.visible = dashed.visible = rings[0].visible = rings[1].visible = false;
      scene.add(solid, dashed, rings[0], rings[1]);
      figure.contacts.push({ solid: solid, dashed: dashed, rings: rings });
    }
    return figure;
  }

  var panels = [];
  var panelsDiv = document.getElementById('panels');
  function makePanel(indices) {
    var scene = new THREE.Scene();
    scene.background = new THREE.Color('#ffffff');
    scene.add(new THREE.HemisphereLight(0xffffff, 0x999999, 0.75));
    var light = new THREE.DirectionalLight(0xffffff, 0.55);
    light.position.set(0.4, 1, 0.8);
    scene.add(light);
    var grid = new THREE.GridHelper(4 * size, 20, 0x9a9a9a, 0xdddddd);
    scene.add(grid);
    var div = document.createElement('div');
    div.className = 'panel';
    var title = document.createElement('div');
    title.className = 'title';
    if (indices.length === 1) {
      title.textContent = clips[indices[0]].label;
    } else {
      title.classList.add('legend');
      indices.forEach(function (i) {
        var span = document.createElement('span');
        span.textContent = clips[i].label;
        span.style.color = clips[i].colour;
        title.appendChild(span);
      });
    }
    var footer = document.createElement('div');
    footer.className = 'footer';
    div.appendChild(title);
    div.appendChild(footer);
    panelsDiv.appendChild(div);
    return { scene: scene, div: div, footer: footer, figures: indices.map(function (i) {
      return makeFigure(clips[i], scene);
    }) };
  }
  if (renderer) {
    if (data.overlay) {
      panels.push(makePanel(clips.map(function (c, i) { return i; })));
    } else {
      clips.forEach(function (c, i) { panels.push(makePanel([i])); });
    }
  }

  // ---- one shared orbit camera ----------------------------------------------------------------------
  var camera = new THREE.PerspectiveCamera(35, 1, size / 100, size * 200);
  var reach = Math.max(size, 2 * first.extent * first.unit);
  var orbit = { target: new THREE.Vector3(0, 0.5 * size, 0), radius: 2.2 * Math.max(size, 0.6 * reach),
    theta: 0.35, phi: 1.35 };
  function placeCamera() {
    var s = Math.sin(orbit.phi);
    camera.position.set(orbit.target.x + orbit.radius * s * Math.sin(orbit.theta),
      orbit.target.y + orbit.radius * Math.cos(orbit.phi),
      orbit.target.z + orbit.radius * s * Math.cos(orbit.theta));
    camera.lookAt(orbit.target);
    dirty = true;
  }
  var drag = null;
  canvas.addEventListener('pointerdown', function (e) {
    drag = { x: e.clientX, y: e.clientY, pan: e.button === 2 || e.shiftKey };
    canvas.setPointerCapture(e.pointerId);
  });
  canvas.addEventListener('pointermove', function (e) {
    if (!drag) {
      return;
    }
    var dx = e.clientX - drag.x, dy = e.clientY - drag.y;
    drag.x = e.clientX;
    drag.y = e.clientY;
    if (drag.pan) {
      var scale = orbit.radius / Math.max(1, stage.clientHeight) * 1.2;
      var right = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 0);
      var upward = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 1);
      orbit.target.addScaledVector(right, -dx * scale).addScaledVector(upward, dy * scale);
    } else {
      orbit.theta -= dx * 0.008;
      orbit.phi = Math.max(0.05, Math.min(Math.PI - 0.05, orbit.phi - dy * 0.008));
    }
    placeCamera();
  });
  canvas.addEventListener('pointerup', function () { drag = null; });
  canvas.addEventListener('contextmenu', function (e) { e.preventDefault(); });
  canvas.addEventListener('wheel', function (e) {
    e.preventDefault();
    orbit.radius = Math.max(size * 0.2, Math.min(size * 80, orbit.radius * Math.exp(e.deltaY * 0.0012)));
    placeCamera();
  }, { passive: false });

  // ---- one frame ------------------------------------------------------------------------------------
  var matrix = new THREE.Matrix4(), quaternion = new THREE.Quaternion(), scaleVector = new THREE.Vector3();
  var a = new THREE.Vector3(), b = new THREE.Vector3(), mid = new THREE.Vector3(), dir = new THREE.Vector3();
  var Y = new THREE.Vector3(0, 1, 0), NO_TURN = new THREE.Quaternion();

  function distance(x, u, v) {
    var dx = x[3 * u] - x[3 * v], dy = x[3 * u + 1] - x[3 * v + 1], dz = x[3 * u + 2] - x[3 * v + 2];
    return Math.sqrt(dx * dx + dy * dy + dz * dz);
  }

  function shortName(name) {
    return /_End$/.test(name) ? name.slice(0, -4) + '\u2032' : name;
  }

  /** The contact pairs of the first clip shown at timeline frame n (segments computed by the project). */
  function activeContacts(n) {
    var result = [];
    if (n >= first.frames) {
      return result;
    }
    for (var s = 0; s < data.contacts.length; s++) {
      var seg = data.contacts[s];
      if (seg[2] > n) {
        break;
      }
      if (n <= seg[3]) {
        result.push(seg);
      }
    }
    return result;
  }

  function drawFigure(figure, n, active) {
    var clip = figure.clip;
    var i = clips.indexOf(clip);
    var f = clipFrame(i, n);
    var x = computeFrame(clip, f);
    var count = clip.names.length;
    for (var v = 0; v < count; v++) {
      display(clip, x, v, a);
      var r = clip.endSites[v] ? jointRadius * 0.8 : clip.parents[v] < 0 ? jointRadius * 1.4 : jointRadius;
      matrix.compose(a, NO_TURN, scaleVector.setScalar(r));
      figure.joints.setMatrixAt(v, matrix);
      var p = clip.parents[v];
      if (p < 0) {
        matrix.makeScale(0, 0, 0);
      } else {
        display(clip, x, p, b);
        dir.subVectors(a, b);
        var length = dir.length();
        if (length > 0) {
          quaternion.setFromUnitVectors(Y, dir.divideScalar(length));
        } else {
          quaternion.identity();
        }
        mid.addVectors(a, b).multiplyScalar(0.5);
        matrix.compose(mid, quaternion, scaleVector.set(boneRadius, length, boneRadius));
      }
      figure.bones.setMatrixAt(v, matrix);
    }
    figure.joints.instanceMatrix.needsUpdate = true;
    figure.bones.instanceMatrix.needsUpdate = true;
    var marked = 0;
    for (var k = 0; k < clip.feet.length; k++) {
      if (clip.planted[k][f]) {
        display(clip, x, clip.feet[k].vertex, a);
        a.y = 0.001 * size;
        matrix.compose(a, NO_TURN, scaleVector.setScalar(jointRadius * 2.2));
        figure.feet.setMatrixAt(marked++, matrix);
      }
    }
    figure.feet.count = marked;
    figure.feet.instanceMatrix.needsUpdate = true;
    figure.notes = [];
    for (var c = 0; c < figure.contacts.length; c++) {
      var lines = figure.contacts[c];
      lines.solid.visible = lines.dashed.visible = lines.rings[0].visible = lines.rings[1].visible = false;
      if (c >= active.length) {
        continue;
      }
      var u = clip.standIn[active[c][0]], w = clip.standIn[active[c][1]];
      if (u === w || u >= count || w >= count) {
        continue;
      }
      var d = distance(x, u, w);
      var kept = d < clip.threshold;
      var line = kept ? lines.solid : lines.dashed;
      display(clip, x, u, a);
      display(clip, x, w, b);
      line.geometry.attributes.position.setXYZ(0, a.x, a.y, a.z);
      line.geometry.attributes.position.setXYZ(1, b.x, b.y, b.z);
      line.geometry.attributes.position.needsUpdate = true;
      if (!kept) {
        line.computeLineDistances();
      }
      line.visible = true;
      lines.rings[0].position.copy(a);
      lines.rings[1].position.copy(b);
      lines.rings[0].visible = lines.rings[1].visible = true;
      figure.notes.push(shortName(clip.names[u]) + '\u2013' + shortName(clip.names[w]) + ' ' + d.toFixed(2) + ' ('
        + (100 * d / clip.height).toFixed(1) + '%)' + (kept ? '' : ' lost'));
    }
    return f;
  }

  var slider = document.getElementById('slider');
  var clock = document.getElementById('clock');
  slider.max = String(timelineFrames - 1);
  var dirty = true;

  function layout() {
    var width = stage.clientWidth, height = stage.clientHeight;
    if (renderer) {
      renderer.setPixelRatio(window.devicePixelRatio || 1);
      renderer.setSize(width, height, false);
    }
    var columns = Math.max(1, panels.length);
    camera.aspect = (width / columns) / Math.max(1, height);
    camera.updateProjectionMatrix();
    panels.forEach(function (panel, i) {
      panel.div.style.left = (i * width / columns) + 'px';
      panel.div.style.width = (width / columns) + 'px';
    });
    dirty = true;
  }

  function draw() {
    slider.value = String(frame);
    clock.textContent = 'frame ' + frame + ' / ' + (timelineFrames - 1) + ' \u00b7 ' + (frame * frameTime).toFixed(3) + ' s';
    if (!renderer) {
      return;
    }
    var active = activeContacts(frame);
    var width = stage.clientWidth, height = stage.clientHeight, columns = panels.length;
    renderer.setScissorTest(true);
    panels.forEach(function (panel, i) {
      var lines = [];
      panel.figures.forEach(function (figure) {
        var f = drawFigure(figure, frame, active);
        var clip = figure.clip;
        var text = (panel.figures.length > 1 ? clip.label + ': ' : '') + 'frame ' + f + ' \u00b7 '
          + (f * clip.frameTime).toFixed(3) + ' s';
        lines.push({ text: text, notes: figure.notes });
      });
      panel.footer.textContent = '';
      lines.forEach(function (line) {
        var div = document.createElement('div');
        div.textContent = line.text;
        if (line.notes.length > 0) {
          var span = document.createElement('span');
          span.className = 'contact';
          span.textContent = ' \u00b7 ' + line.notes.join(' \u00b7 ');
          div.appendChild(span);
        }
        panel.footer.appendChild(div);
      });
      var left = Math.round(i * width / columns), w = Math.round((i + 1) * width / columns) - left;
      renderer.setViewport(left, 0, w, height);
      renderer.setScissor(left, 0, w, height);
      renderer.render(panel.scene, camera);
    });
    dirty = false;
  }

  // ---- playback -------------------------------------------------------------------------------------
  var playing = false, playClock = 0, playFrom = 0, lastTick = 0;
  var playButton = document.getElementById('play');
  var speed = document.getElementById('speed');
  function setPlaying(on) {
    playing = on && timelineFrames > 1;
    playButton.textContent = playing ? 'pause' : 'play';
    playFrom = frame;
    playClock = 0;
    lastTick = performance.now();
  }
  function goTo(n) {
    frame = Math.max(0, Math.min(timelineFrames - 1, n));
    draw();
  }
  playButton.addEventListener('click', function () { setPlaying(!playing); });
  speed.addEventListener('change', function () { setPlaying(playing); });
  slider.addEventListener('input', function () {
    goTo(Number(slider.value));
    if (playing) {
      setPlaying(true);
    }
  });
  window.addEventListener('keydown', function (e) {
    if (e.target && (e.target.tagName === 'SELECT' || (e.key === ' ' && e.target.tagName === 'BUTTON'))) {
      return; // the select's own keys; space on the play button clicks it
    }
    var step = e.shiftKey ? 10 : 1;
    if (e.key === 'ArrowRight' || e.key === 'ArrowLeft') {
      e.preventDefault();
      setPlaying(false);
      goTo(frame + (e.key === 'ArrowRight' ? step : -step));
    } else if (e.key === ' ') {
      e.preventDefault();
      setPlaying(!playing);
    } else if (e.key === 'Home' || e.key === 'End') {
      e.preventDefault();
      goTo(e.key === 'Home' ? 0 : timelineFrames - 1);
    }
  });
  window.addEventListener('resize', layout);

  /** One step of playback at time now (ms): the frame of the time played so far, drawn if it changed. */
  function advance(now) {
    if (playing) {
      playClock += (now - lastTick) / 1000 * Number(speed.value);
      var n = playFrom + Math.floor(playClock / (frameTime > 0 ? frameTime : 1 / 30));
      if (n >= timelineFrames) {
        playFrom = 0;
        playClock = 0;
        n = 0;
      }
      if (n !== frame) {
        frame = n;
        dirty = true;
      }
    }
    lastTick = now;
    if (dirty) {
      draw();
    }
  }

  function tick(now) {
    advance(now);
    window.requestAnimationFrame(tick);
  }

  layout();
  placeCamera();
  draw();
  window.requestAnimationFrame(tick);
  window.viewer = { clips: clips, positionsAt: positionsAt, clipFrame: clipFrame, timelineFrames: timelineFrames,
    goTo: goTo, advance: advance, frame: function () { return frame; } };
  var timing = { decodeMs: decodeMs, readyMs: performance.now(),
    heapMB: performance.memory ? performance.memory.usedJSHeapSize / 1e6 : null };
  if (check !== null && params.get('bench') !== null && renderer) {
    // the cost of one frame: positions and meshes of every panel, then with drawing (software GL here)
    var steps = Math.min(300, timelineFrames), from = frame, t = performance.now();
    for (var s = 0; s < steps; s++) {
      var active = activeContacts((from + s) % timelineFrames);
      panels.forEach(function (panel) {
        panel.figures.forEach(function (figure) { drawFigure(figure, (from + s) % timelineFrames, active); });
      });
    }
    timing.updateMsPerFrame = (performance.now() - t) / steps;
    var draws = Math.min(30, timelineFrames);
    t = performance.now();
    for (var s = 0; s < draws; s++) {
      frame = (from + s) % timelineFrames;
      draw();
      renderer.getContext().finish();
    }
    timing.drawMsPerFrame = (performance.now() - t) / draws;
    goTo(from);
  }
  document.getElementById('timing').textContent = JSON.stringify(timing);
  if (window.viewerErrors.length > 0) {
    document.getElementById('errors').textContent = window.viewerErrors.join('\n');
  }
})();
