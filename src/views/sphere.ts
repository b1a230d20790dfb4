/**
 * The construction on the sphere S²: A and B dragged on the surface (a pure projectToSphere of the pointer
 * ray), the great-circle arc, chord AB, E, F, M, K, the slerp and nlerp trails and equal-t ticks, and the
 * subdivision nodes with the piecewise-nlerp point. Dragging empty space orbits the camera instead.
 * `step` reveals the construction in the circle's order (src/state/stage.ts), and the colours follow the
 * scheme in force (the projector's dark palette included), recoloured in place.
 */
import {
  AmbientLight, BufferAttribute, BufferGeometry, DirectionalLight, FrontSide, Line, LineBasicMaterial, LineSegments,
  Mesh, MeshBasicMaterial, MeshPhongMaterial, Points, PointsMaterial, Raycaster, SphereGeometry, Vector2, Vector3,
  type Color,
} from 'three';
import { closestOnSphere, MAX_DRAWN_NODES, projectToSphere } from '../math';
import type { Model, ModelKey } from '../state/derive';
import type { ModelSource } from '../state/model';
import type { State, Vec3 } from '../state/schema';
import type { Store } from '../state/store';
import { fmt, tr } from '../i18n';
import { el, ownTransform, setAttr, setText, svgEl } from '../ui/dom';
import { leaderLine, markerBox, placeLabels, type Box, type LabelRequest } from './placer';
import { dragPoints } from '../ui/drag';
import { createGlView, makeLabel, type GlView } from './gl';
import { followScheme, type SceneColors } from './palette';
import { revealed, type StagePart } from '../state/stage';
import type { SceneToken } from '../methods/palette';
import { mountSphereHandles, type SphereHandles } from '../a11y/sphereHandles';

const ARC_N = 129;
const TICKS = 21;

function lineOf(count: number, opacity = 1): Line {
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(new Float32Array(count * 3), 3));
  return new Line(g, new LineBasicMaterial({ transparent: opacity < 1, opacity }));
}

function pointsOf(count: number, size: number): Points {
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(new Float32Array(count * 3), 3));
  return new Points(g, new PointsMaterial({ size, sizeAttenuation: false }));
}

/** The part of the circle's construction each listed point belongs to (what `step` reveals it with). */
const LIST_PART: Record<'A' | 'B' | 'E' | 'F' | 'M' | 'K', StagePart> = { A: 'base', B: 'base', E: 'E', F: 'F', M: 'M', K: 'K' };

function setPositions(obj: Line | Points, pts: ReadonlyArray<ArrayLike<number>>, scale = 1, count = pts.length): void {
  const attr = obj.geometry.getAttribute('position') as BufferAttribute;
  const arr = attr.array as Float32Array;
  const n = Math.min(count, pts.length, arr.length / 3);
  for (let i = 0; i < n; i++) {
    arr[3 * i] = pts[i]![0]! * scale;
    arr[3 * i + 1] = pts[i]![1]! * scale;
    arr[3 * i + 2] = pts[i]![2]! * scale;
  }
  attr.needsUpdate = true;
  obj.geometry.setDrawRange(0, n);
  obj.geometry.computeBoundingSphere();
}

export interface SphereDebug { info(): { geometries: number; textures: number; programs: number } | null }

export function mountSphere(host: HTMLElement, store: Store, model: ModelSource): { dispose(): void; debug: SphereDebug } {
  const wrap = el('div', { class: 'figure sphere-figure' });
  const stageEl = el('div', { class: 'gl-stage' });
  const message = el('div', { class: 'figure-notice', role: 'status', hidden: '' });
  const list = el('ul', { class: 'coords' });
  const items = new Map<string, HTMLElement>();
  const rows = new Map<keyof typeof LIST_PART, HTMLElement>();
  for (const n of ['A', 'B', 'E', 'F', 'M', 'K'] as const) {
    const li = el('li', {});
    rows.set(n, li);
    li.append(el('span', { class: 'coord-name' }, n));
    const v = el('span', { 'data-point3d': n });
    li.append(v);
    list.append(li);
    items.set(n, v);
  }
  stageEl.append(message);
  wrap.append(stageEl, list);
  host.append(wrap);

  let view: GlView | null = null;
  const offs: Array<() => void> = [];
  let handles3d: SphereHandles | null = null; // A and B as keyboard sliders (issue 14)
  let messageKey: 'sphere.noWebgl' | 'sphere.lost' | null = null;
  const showMessage = (key: typeof messageKey) => {
    messageKey = key;
    message.hidden = key === null;
    setText(message, key ? tr(model.get().state.lang, key) : '');
    wrap.dataset.gl = key === 'sphere.noWebgl' ? 'none' : key === 'sphere.lost' ? 'lost' : 'ok';
  };
  // The coordinates come from the model, whatever the renderer is doing (no WebGL, or its context lost).
  const fillCoords = (m: Model) => {
    const c = m.sphere;
    for (const [k, p] of [['A', m.state.sa], ['B', m.state.sb], ['E', c.E], ['F', c.F], ['M', c.M], ['K', c.K]] as const) {
      setText(items.get(k)!, p.map((v) => fmt('en', v, 4)).join(', '));
    }
    setAttr(wrap, 'data-status', c.status);
  };
  // the list reveals its points with the figure (and without WebGL it is the figure)
  const revealList = (step: number) => {
    for (const [k, li] of rows) li.hidden = !revealed(LIST_PART[k], step);
    wrap.dataset.step = String(step);
  };
  fillCoords(model.get());
  revealList(model.get().state.step);
  offs.push(model.subscribe((m, changed) => {
    if (changed.has('sphere')) fillCoords(m);
    if (changed.has('step')) revealList(m.state.step);
    if (changed.has('lang') && messageKey) showMessage(messageKey);
  }));

  // Scene objects (created only if WebGL exists).
  let draw = () => {};
  const result = createGlView(stageEl, () => draw(), (lost) => showMessage(lost ? 'sphere.lost' : null));
  if ('ok' in result) {
    showMessage('sphere.noWebgl');
  } else {
    view = result;
    const { scene, camera, canvas, overlay } = view;
    showMessage(null);
    handles3d = mountSphereHandles(stageEl, store, model, true);
    scene.add(new AmbientLight(0xffffff, 1.6));
    const sun = new DirectionalLight(0xffffff, 1.4);
    sun.position.set(3, 4, 5);
    scene.add(sun);
    // every material with the palette token it is painted in, recoloured when the scheme changes
    const paint: Array<[{ color: Color }, SceneToken]> = [];
    const painted = <T extends { material: { color: Color } | unknown }>(o: T, token: SceneToken): T => {
      paint.push([o.material as { color: Color }, token]);
      return o;
    };
    // 48 × 32 segments: the outline strays at most 1.3e-3 of the canvas's height from a circle at the default
    // camera (0.7 px on a 1920 × 1080 projector; 3.7e-3 zoomed fully in), against 6.5e-4 for 64 × 48. A software
    // renderer's time goes on triangles: with 64 × 48 and 20 × 14 markers its process ran at ~90 % of a core
    // during a drag, ~82 % now.
    const globe = painted(new Mesh(new SphereGeometry(1, 48, 32), new MeshPhongMaterial({
      transparent: true, opacity: 0.22, depthWrite: false, side: FrontSide, shininess: 40,
    })), 'globe');
    scene.add(globe);
    // Graticule: meridians every 30°, parallels every 30°.
    const grat: number[] = [];
    for (let lon = 0; lon < 360; lon += 30) {
      for (let k = 0; k < 48; k++) {
        for (const j of [k, k + 1]) {
          const lat = -90 + (180 * j) / 48;
          const [la, lo] = [(lat * Math.PI) / 180, (lon * Math.PI) / 180];
          grat.push(Math.cos(la) * Math.cos(lo), Math.sin(la), Math.cos(la) * Math.sin(lo));
        }
      }
    }
    for (let lat = -60; lat <= 60; lat += 30) {
      for (let k = 0; k < 96; k++) {
        for (const j of [k, k + 1]) {
          const [la, lo] = [(lat * Math.PI) / 180, (2 * Math.PI * j) / 96];
          grat.push(Math.cos(la) * Math.cos(lo), Math.sin(la), Math.cos(la) * Math.sin(lo));
        }
      }
    }
    const gg = new BufferGeometry();
    gg.setAttribute('position', new BufferAttribute(new Float32Array(grat), 3));
    scene.add(painted(new LineSegments(gg, new LineBasicMaterial({ transparent: true, opacity: 0.28 })), 'graticule'));

    const arc = painted(lineOf(ARC_N, 0.45), 'slerp');
    const chord = painted(lineOf(2), 'ink');
    const rayF = painted(lineOf(2), 'nlerp');
    const rayM = painted(lineOf(2), 'slerp');
    const trailM = painted(lineOf(ARC_N), 'slerp');
    const trailF = painted(lineOf(ARC_N), 'nlerp');
    const ticksM = painted(pointsOf(TICKS, 6), 'slerp');
    const ticksF = painted(pointsOf(TICKS, 6), 'nlerp');
    const nodes = painted(pointsOf(MAX_DRAWN_NODES, 9), 'piecewise');
    scene.add(arc, chord, rayF, rayM, trailM, trailF, ticksM, ticksF, nodes);
    const ball = (token: SceneToken, r: number) => {
      // 12 × 8: a marker is at most ~15 px across, where more triangles are smaller than a pixel
      const m = painted(new Mesh(new SphereGeometry(r, 12, 8), new MeshBasicMaterial()), token);
      scene.add(m);
      return m;
    };
    const marks = {
      O: ball('ink', 0.025), A: ball('ink', 0.045), B: ball('ink', 0.045), E: ball('nlerp', 0.03),
      F: ball('nlerp', 0.04), M: ball('slerp', 0.04), K: ball('slerp', 0.03), P: ball('piecewise', 0.036),
    };
    offs.push(followScheme(model, (C: SceneColors, scheme) => {
      for (const [mat, token] of paint) mat.color.setHex(C[token]);
      // what the scene now draws with, read back from its materials (for tests and the curious)
      wrap.dataset.scheme = scheme;
      wrap.dataset.sceneInk = `#${marks.A.material.color.getHexString()}`;
      wrap.dataset.sceneSlerp = `#${marks.M.material.color.getHexString()}`;
      view!.request();
    }));
    const labels = Object.fromEntries(Object.keys(marks).map((k) => [k, makeLabel(overlay, k, `gl-label gl-label-placed gl-label-${k}`)])) as Record<keyof typeof marks, HTMLElement>;
    for (const [k, l] of Object.entries(labels)) l.dataset.label = k;
    // Leader lines for labels the placer had to move away from their point.
    const leaderSvg = overlay.appendChild(svgEl('svg', { class: 'gl-leaders', 'aria-hidden': 'true' }));
    const leaders = Object.fromEntries(Object.keys(marks).map((k) => [k, leaderSvg.appendChild(svgEl('line', { class: 'leader', visibility: 'hidden' }))])) as Record<keyof typeof marks, SVGLineElement>;
    const radii = Object.fromEntries(Object.entries(marks).map(([k, m]) => [k, (m.geometry as SphereGeometry).parameters.radius])) as Record<keyof typeof marks, number>;
    // label boxes, measured once per size of type (a layout read per frame would cost the drag its budget)
    const sizes = new Map<string, { w: number; h: number }>();
    const place = ownTransform(); // each label's transform, written when it moves
    let sizeKey = '';
    const tmp = new Vector3();
    const camDir = new Vector3();
    const O3 = [0, 0, 0];
    let lastArc: Model['sphereArc'] | null = null;

    draw = () => {
      camera.updateMatrixWorld(); // OrbitControls moved it: project labels with this frame's matrices
      const m = model.get();
      const s = m.state;
      const c = m.sphere;
      const ok = c.status === 'ok';
      // the reveal step, in the circle's order: A, B, O and the arc; the chord; E; F; M; K; ticks and trails; nodes and P
      const step = s.step;
      marks.A.position.set(...s.sa);
      marks.B.position.set(...s.sb);
      for (const [k, p] of [['E', c.E], ['F', c.F], ['M', c.M], ['K', c.K]] as const) {
        marks[k].position.set(p[0]!, p[1]!, p[2]!);
        marks[k].visible = ok && revealed(k, step);
      }
      setPositions(rayF, [O3, c.F]);
      setPositions(rayM, [O3, c.M]);
      arc.visible = ok;
      chord.visible = revealed('chord', step);
      rayF.visible = marks.F.visible;
      rayM.visible = marks.M.visible;
      for (const o of [trailM, trailF, ticksM, ticksF]) o.visible = ok && revealed('ticks', step);
      // The arc, the chord and the equal-t ticks depend on A and B only: rebuilt when they change.
      if (m.sphereArc !== lastArc) {
        setPositions(chord, [s.sa, s.sb]);
        if (ok) {
          setPositions(arc, m.sphereArc.arc);
          setPositions(ticksM, m.sphereArc.slerpTicks, 1.03);
          setPositions(ticksF, m.sphereArc.nlerpTicks, 0.97);
        }
        lastArc = m.sphereArc;
      }
      if (ok) {
        // Trails: the part of the arc each point has covered so far (nlerp's is shorter, then longer).
        setPositions(trailM, m.sphereTrails.slerp, 1.012, m.sphereTrails.count);
        setPositions(trailF, m.sphereTrails.nlerp, 0.988, m.sphereTrails.count);
      }
      const showNodes = ok && revealed('nodes', step) && s.subdivision && m.nodes.length > 2 && m.piecewise !== null;
      nodes.visible = showNodes;
      marks.P.visible = showNodes;
      if (showNodes) {
        setPositions(nodes, m.nodes);
        const P = m.piecewise!.point;
        marks.P.position.set(P[0]!, P[1]!, P[2]!);
      }
      // Labels: project each marker, then place every label on its measured box next to its point (never
      // over another label or a marker); those behind the sphere are dimmed.
      const w = canvas.clientWidth;
      const h = canvas.clientHeight;
      camDir.copy(camera.position).normalize();
      const key = `${s.presenting}|${w > 700}`;
      if (key !== sizeKey) { sizes.clear(); sizeKey = key; }
      const focal = h / 2 / Math.tan((camera.fov * Math.PI) / 360);
      const reqs: LabelRequest[] = [];
      const boxes: Box[] = [];
      for (const [k, mk] of Object.entries(marks) as Array<[keyof typeof marks, Mesh]>) {
        const l = labels[k];
        // (each write of `hidden` is an attribute change even when the value is the same: compare first)
        if (!mk.visible) { if (!l.hidden) l.hidden = true; setAttr(leaders[k], 'visibility', 'hidden'); continue; }
        if (l.hidden) l.hidden = false;
        tmp.copy(mk.position).project(camera);
        const x = ((tmp.x + 1) / 2) * w;
        const y = ((1 - tmp.y) / 2) * h;
        const rpx = Math.max(3, (radii[k] * focal) / Math.max(0.1, camera.position.distanceTo(mk.position))) + 1;
        const behind = k !== 'O' && mk.position.length() > 0.5 && mk.position.dot(camDir) < 0.25 * mk.position.length();
        l.classList.toggle('behind', behind);
        let size = sizes.get(k);
        if (!size) { size = { w: l.offsetWidth, h: l.offsetHeight }; sizes.set(k, size); }
        // outward from the sphere's centre on screen, so labels sit off the construction
        const [ox, oy] = screenOf([0, 0, 0]);
        reqs.push({ id: k, x, y, r: rpx, w: size.w, h: size.h, dx: x - ox!, dy: y - oy! });
        boxes.push(markerBox(x, y, rpx));
      }
      const order = ['A', 'B', 'M', 'F', 'O', 'E', 'K', 'P'];
      reqs.sort((a, b) => order.indexOf(a.id) - order.indexOf(b.id));
      for (const p of placeLabels(reqs, boxes, [], { x: 2, y: 2, w: w - 4, h: h - 4 }, { step: 8 })) {
        const k = p.id as keyof typeof marks;
        place(labels[k], `translate(${p.box.x.toFixed(1)}px, ${p.box.y.toFixed(1)}px)`);
        const rq = reqs.find((q) => q.id === k)!;
        const ll = p.leader ? leaderLine(rq.x, rq.y, rq.r, p.box) : null;
        setAttr(leaders[k], 'visibility', ll ? 'visible' : 'hidden');
        if (ll) {
          setAttr(leaders[k], 'x1', ll[0].toFixed(1)); setAttr(leaders[k], 'y1', ll[1].toFixed(1));
          setAttr(leaders[k], 'x2', ll[2].toFixed(1)); setAttr(leaders[k], 'y2', ll[3].toFixed(1));
        }
      }
      const [ax, ay] = screenOf(s.sa);
      const [bx, by] = screenOf(s.sb);
      handles3d?.place('sa', ax!, ay!);
      handles3d?.place('sb', bx!, by!);
    };

    // Dragging A or B: a pointer that starts within 24 px of either takes the drag from OrbitControls.
    const ray = new Raycaster();
    const ndc = new Vector2();
    const screenOf = (p: Vec3) => {
      tmp.set(...p).project(camera);
      return [((tmp.x + 1) / 2) * canvas.clientWidth, ((1 - tmp.y) / 2) * canvas.clientHeight];
    };
    offs.push(dragPoints<'sa' | 'sb', [number[], number[]]>(canvas, {
      pick: (e) => {
        const r = canvas.getBoundingClientRect();
        const px = e.clientX - r.left;
        const py = e.clientY - r.top;
        const s = store.get();
        const cam = camera.position.clone().normalize();
        let best: 'sa' | 'sb' | null = null;
        let bestD = 24;
        for (const k of ['sa', 'sb'] as const) {
          const p = s[k];
          if (p[0] * cam.x + p[1] * cam.y + p[2] * cam.z < 0) continue; // on the far side
          const [sx, sy] = screenOf(p);
          const d = Math.hypot(sx! - px, sy! - py);
          if (d < bestD) { bestD = d; best = k; }
        }
        return best;
      },
      locate: (e) => {
        const r = canvas.getBoundingClientRect();
        ndc.set(((e.clientX - r.left) / r.width) * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1);
        ray.setFromCamera(ndc, camera);
        return [ray.ray.origin.toArray(), ray.ray.direction.toArray()];
      },
      // onto the sphere: where the ray meets it, or the silhouette point nearest to the ray when it misses
      constrain: ([o, d]) => (projectToSphere(o, d) ?? closestOnSphere(o, d))?.map((v) => Math.round(v * 1e6) / 1e6) ?? null,
      commit: (k, v) => { if (v) store.set({ [k]: v as Vec3 } as Partial<State>); },
      onStart: () => { view!.controls.enabled = false; handles3d?.hold(true); },
      onEnd: () => { view!.controls.enabled = true; handles3d?.hold(false); },
    }, { capture: true }));
    offs.push(model.subscribe((_, changed) => {
      if (['sphere', 'sphereArc', 'nodes', 'piecewise', 'subdivision', 'lang', 'step'].some((k) => changed.has(k as ModelKey))) view!.request();
    }));
    view.request();
  }
  if (!view) {
    handles3d = mountSphereHandles(wrap, store, model, false);
    wrap.insertBefore(handles3d.element, list);
  }
  const hint = el('p', { class: 'hint sphere-hint' });
  wrap.append(hint);
  const hintText = () => { const L = model.get().state.lang; setText(hint, tr(L, 'sphere.hint')); setAttr(list, 'aria-label', tr(L, 'sphere.coords')); };
  hintText();
  offs.push(model.subscribe((_, ch) => { if (ch.has('lang')) hintText(); }));

  return {
    dispose() {
      offs.forEach((o) => o());
      handles3d?.dispose();
      view?.dispose();
      wrap.remove();
    },
    debug: {
      info: () => (view ? { geometries: view.renderer.info.memory.geometries, textures: view.renderer.info.memory.textures, programs: view.renderer.info.programs?.length ?? 0 } : null),
    },
  };
}
