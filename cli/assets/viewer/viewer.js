// The page of `asmc view`: the units of a task spec as instanced boxes (one InstancedMesh per
// colour group), the openings as outlines, a laying-step slider with a play button, a course
// filter and a click that shows a unit's record. Reads the data of the `asmrep-data` element,
// which lists the units in laying order: step k shows the first k of them.
// `window.asmrepViewer` is the handle the browser test (cli/tests/browser) drives.
/* global THREE */
"use strict";

(function main() {
  const started = performance.now();
  const data = JSON.parse(document.getElementById("asmrep-data").textContent);
  const units = data.units;
  const wall = data.wall;
  const info = document.getElementById("info");
  const host = document.getElementById("scene");
  const slider = document.getElementById("step");
  const play = document.getElementById("play");
  const count = document.getElementById("count");
  const courseSelect = document.getElementById("course");

  document.title = `asmrep view: ${data.title}`;
  document.getElementById("title").textContent = data.title;
  const legend = document.getElementById("legend");
  for (const group of data.groups) {
    const row = document.createElement("div");
    const swatch = document.createElement("span");
    swatch.className = "swatch";
    swatch.style.background = group.colour;
    row.append(swatch, group.label);
    legend.append(row);
  }

  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  } catch (error) {
    info.textContent = `This browser cannot draw the wall (WebGL): ${error.message}`;
    return;
  }
  renderer.setPixelRatio(window.devicePixelRatio);
  host.append(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color("#eef1f4");
  scene.add(new THREE.HemisphereLight(0xffffff, 0x888888, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  scene.add(sun);

  // World coordinates can be far from 0 (a georeferenced model); float32 instance matrices keep
  // millimetres only near the origin, so everything is drawn relative to the wall's origin.
  const origin = new THREE.Vector3().fromArray(wall.origin);
  const xAxis = new THREE.Vector3().fromArray(wall.x_axis);
  const yAxis = new THREE.Vector3().fromArray(wall.y_axis);
  const zAxis = new THREE.Vector3().fromArray(wall.z_axis);
  const wallPoint = (x, y, z) =>
    new THREE.Vector3().addScaledVector(xAxis, x).addScaledVector(yAxis, y).addScaledVector(zAxis, z);

  // One matrix per unit (a unit cube scaled to its size, turned and placed), kept to copy into
  // the meshes whenever the step or the course filter changes.
  const matrices = new Float32Array(units.length * 16);
  const matrix = new THREE.Matrix4();
  const position = new THREE.Vector3();
  const rotation = new THREE.Quaternion();
  const scale = new THREE.Vector3();
  units.forEach((unit, i) => {
    position.fromArray(unit.position).sub(origin);
    rotation.fromArray(unit.orientation);
    scale.fromArray(unit.size);
    matrix.compose(position, rotation, scale).toArray(matrices, i * 16);
  });

  const box = new THREE.BoxGeometry(1, 1, 1);
  const meshes = data.groups.map((group, g) => {
    const size = units.filter((u) => u.group === g).length;
    const mesh = new THREE.InstancedMesh(box, new THREE.MeshLambertMaterial({ color: group.colour }), size);
    mesh.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
    // Which unit each drawn instance is, for picking.
    mesh.userData.shown = new Int32Array(size);
    scene.add(mesh);
    return mesh;
  });

  // The wall's outline and each opening's, on both faces.
  const outline = [];
  const rectangle = (x0, x1, z0, z1) => {
    for (const y of [0, wall.thickness]) {
      const corners = [wallPoint(x0, y, z0), wallPoint(x1, y, z0), wallPoint(x1, y, z1), wallPoint(x0, y, z1)];
      corners.forEach((corner, i) => outline.push(corner, corners[(i + 1) % 4]));
    }
  };
  rectangle(0, wall.length, 0, wall.height);
  for (const o of wall.openings) {
    rectangle(o.x_min, o.x_max, o.z_min, o.z_max);
  }
  const lines = new THREE.LineSegments(
    new THREE.BufferGeometry().setFromPoints(outline),
    new THREE.LineBasicMaterial({ color: "#2a6bb0" }),
  );
  scene.add(lines);

  // A three-quarter view of the wall's face, far enough to see all of it.
  const centre = wallPoint(wall.length / 2, wall.thickness / 2, wall.height / 2);
  const radius = Math.max(0.5 * Math.hypot(wall.length, wall.height, wall.thickness), 0.1);
  const camera = new THREE.PerspectiveCamera(40, 1, radius / 1000, radius * 20);
  camera.up.copy(zAxis);
  const distance = radius / Math.sin(THREE.MathUtils.degToRad(20));
  const view = new THREE.Vector3()
    .addScaledVector(yAxis, -0.85)
    .addScaledVector(xAxis, -0.35)
    .addScaledVector(zAxis, 0.3)
    .normalize();
  camera.position.copy(centre).addScaledVector(view, distance);
  sun.position.copy(camera.position).addScaledVector(zAxis, distance);
  sun.target.position.copy(centre);
  scene.add(sun.target);
  const controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.target.copy(centre);
  controls.update();

  let step = units.length;
  let course = null;
  let shown = 0;

  function render() {
    renderer.render(scene, camera);
  }

  function resize() {
    const width = host.clientWidth || 1;
    const height = host.clientHeight || 1;
    renderer.setSize(width, height, false);
    camera.aspect = width / height;
    camera.updateProjectionMatrix();
    render();
  }

  // Copies the matrices of the units shown (laid by `step`, in the chosen course) into their
  // meshes, in laying order.
  function update() {
    const filled = meshes.map(() => 0);
    for (let i = 0; i < step; i++) {
      const unit = units[i];
      if (course !== null && unit.course !== course) {
        continue;
      }
      const mesh = meshes[unit.group];
      const n = filled[unit.group]++;
      mesh.instanceMatrix.array.set(matrices.subarray(i * 16, i * 16 + 16), n * 16);
      mesh.userData.shown[n] = i;
    }
    shown = 0;
    meshes.forEach((mesh, g) => {
      mesh.count = filled[g];
      mesh.instanceMatrix.needsUpdate = true;
      // Culling and picking test the instances' bounds first: they changed.
      mesh.computeBoundingSphere();
      shown += filled[g];
    });
    slider.value = String(step);
    count.textContent = `${step} / ${units.length} laid, ${shown} shown`;
    render();
  }

  function setStep(k) {
    step = Math.max(0, Math.min(units.length, Math.round(Number(k)) || 0));
    update();
  }

  function setCourse(c) {
    course = c === null || c === "" ? null : Number(c);
    courseSelect.value = course === null ? "" : String(course);
    update();
  }

  function describe(i) {
    const unit = units[i];
    const mm = (m) => `${Math.round(m * 10000) / 10} mm`;
    const kind = unit.cut ? `${unit.kind} (${unit.cut})` : unit.kind;
    return [
      `id: ${unit.id}`,
      `kind: ${kind}`,
      `size: ${unit.size.map(mm).join(" × ")}`,
      `course: ${unit.course}`,
      `supports: ${unit.supports.length ? unit.supports.join(", ") : "none (on the base)"}`,
      `sequence: ${i + 1} of ${units.length}`,
      ...(data.groups[unit.group].name === "built" ? ["built (measured on site)"] : []),
    ].join("\n");
  }

  const raycaster = new THREE.Raycaster();
  const pointer = new THREE.Vector2();

  // The unit drawn at (x, y) in the page's CSS pixels, shown in the info panel; null for none.
  function pick(x, y) {
    const rect = renderer.domElement.getBoundingClientRect();
    pointer.set(((x - rect.left) / rect.width) * 2 - 1, -((y - rect.top) / rect.height) * 2 + 1);
    raycaster.setFromCamera(pointer, camera);
    const hit = raycaster.intersectObjects(meshes, false)[0];
    if (!hit) {
      info.textContent = "No unit there.";
      return null;
    }
    const i = hit.object.userData.shown[hit.instanceId];
    info.textContent = describe(i);
    return units[i].id;
  }

  // Where a unit's centre is drawn, in the page's CSS pixels.
  function screenPoint(id) {
    const i = units.findIndex((u) => u.id === id);
    if (i < 0) {
      return null;
    }
    const p = new THREE.Vector3().fromArray(units[i].position).sub(origin).project(camera);
    const rect = renderer.domElement.getBoundingClientRect();
    return { x: rect.left + ((p.x + 1) / 2) * rect.width, y: rect.top + ((1 - p.y) / 2) * rect.height };
  }

  // A click selects; a drag turns the view and selects nothing.
  let down = null;
  renderer.domElement.addEventListener("pointerdown", (e) => {
    down = { x: e.clientX, y: e.clientY };
  });
  renderer.domElement.addEventListener("pointerup", (e) => {
    if (down && Math.hypot(e.clientX - down.x, e.clientY - down.y) < 4) {
      pick(e.clientX, e.clientY);
    }
    down = null;
  });

  slider.max = String(units.length);
  slider.addEventListener("input", () => {
    stop();
    setStep(slider.value);
  });
  for (let c = 0; c < data.courses; c++) {
    const option = document.createElement("option");
    option.value = String(c);
    option.textContent = String(c);
    courseSelect.append(option);
  }
  courseSelect.addEventListener("change", () => setCourse(courseSelect.value));

  // Play lays the whole sequence in about 20 s, whatever its length.
  let playing = null;
  function stop() {
    if (playing !== null) {
      cancelAnimationFrame(playing);
      playing = null;
      play.textContent = "Play";
    }
  }
  function frame() {
    if (step >= units.length) {
      stop();
      return;
    }
    setStep(step + Math.max(1, Math.ceil(units.length / 1200)));
    playing = requestAnimationFrame(frame);
  }
  play.addEventListener("click", () => {
    if (playing !== null) {
      stop();
      return;
    }
    if (step >= units.length) {
      setStep(0);
    }
    play.textContent = "Pause";
    playing = requestAnimationFrame(frame);
  });

  controls.addEventListener("change", render);
  window.addEventListener("resize", resize);
  resize();
  update();

  window.asmrepViewer = {
    unitCount: units.length,
    shown: () => shown,
    setStep,
    setCourse,
    pick,
    screenPoint,
    // From navigation start to the first frame drawn: parsing the page and the data included.
    loadMs: performance.now(),
    setupMs: performance.now() - started,
  };
})();
