/**
 * Rotations (S³): one object turning from orientation qA to qB three ways, overlaid: slerp (solid), nlerp
 * and piecewise nlerp at the shared tolerance (outlines), with the end orientation as a faint ghost. Shows the rotation angle and the arc on S³ (its half), and the
 * q ≡ −q choice: taking the long way turns 360° − θ instead of θ.
 */
import {
  AmbientLight, BoxGeometry, ConeGeometry, DirectionalLight, EdgesGeometry, Group, Mesh,
  MeshStandardMaterial, type BufferGeometry,
} from 'three';
import { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import { LineSegments2 } from 'three/examples/jsm/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/examples/jsm/lines/LineSegmentsGeometry.js';
import type { Model } from '../state/derive';
import type { ModelSource } from '../state/model';
import type { State } from '../state/schema';
import type { Store } from '../state/store';
import { degs, fmt, pct, tr, type MessageKey } from '../i18n';
import { el, on, setAttr, setText } from '../ui/dom';
import { checkTyped, fieldNumber } from './fields';
import { createGlView, type GlView } from './gl';
import { followScheme } from './palette';
import type { Notices } from './notices';

const RAD = Math.PI / 180;

export const ROTATION_PRESETS: Array<{ key: MessageKey; qa: State['qa']; qb: State['qb'] }> = [
  { key: 'rot.preset120', qa: [0, 0, 1, 0], qb: [0, 0, 1, 120] },
  { key: 'rot.preset90xy', qa: [1, 0, 0, 90], qb: [0, 1, 0, 90] },
  { key: 'rot.preset170', qa: [0, 1, 0, 0], qb: [0.6, 0.8, 0, 170] },
  { key: 'rot.preset340', qa: [0, 0, 1, 0], qb: [0, 0, 1, 340] },
];


/** The aeroplane's parts: a geometry, whether it is painted in the method's colour (else grey), and its placement. */
function planeParts(): Array<{ geom: BufferGeometry; body: boolean; at?: [number, number, number]; rz?: number }> {
  return [
    { geom: new BoxGeometry(1.3, 0.22, 0.22), body: true },
    { geom: new ConeGeometry(0.15, 0.4, 16), body: true, at: [0.85, 0, 0], rz: -Math.PI / 2 },
    { geom: new BoxGeometry(0.34, 0.04, 1.5), body: false, at: [0.1, 0, 0] },
    { geom: new BoxGeometry(0.22, 0.42, 0.04), body: true, at: [-0.55, 0.26, 0] },
    { geom: new BoxGeometry(0.2, 0.03, 0.55), body: false, at: [-0.55, 0.05, 0] },
  ];
}

const SCALE = 1.3;

/** A solid aeroplane (slerp's, or the faint ghost of the end orientation); its colours are set by the caller. */
function plane(opacity = 1): { group: Group; body: MeshStandardMaterial; grey: MeshStandardMaterial } {
  const g = new Group();
  // a little of its own colour as emission: the faces turned from the light keep the method's colour
  const body = new MeshStandardMaterial({ roughness: 0.5, metalness: 0.1, emissiveIntensity: 0.45 });
  const grey = new MeshStandardMaterial({ roughness: 0.6 });
  if (opacity < 1) for (const m of [body, grey]) { m.transparent = true; m.opacity = opacity; m.depthWrite = false; }
  for (const p of planeParts()) {
    const mesh = new Mesh(p.geom, p.body ? body : grey);
    if (p.at) mesh.position.set(...p.at);
    if (p.rz) mesh.rotation.z = p.rz;
    g.add(mesh);
  }
  g.scale.setScalar(SCALE);
  return { group: g, body, grey };
}

/**
 * The same aeroplane as an outline 3 px wide, drawn over everything: nlerp's and piecewise nlerp's copies.
 * (WebGL draws plain lines 1 px wide; LineSegments2 draws them as screen-space quads of any width.)
 */
function outline(order: number): { group: Group; material: LineMaterial } {
  const g = new Group();
  const mat = new LineMaterial({ linewidth: 3, depthTest: false, transparent: true, opacity: 0.95 });
  for (const p of planeParts()) {
    const edges = new EdgesGeometry(p.geom, 20);
    const lines = new LineSegments2(new LineSegmentsGeometry().fromEdgesGeometry(edges), mat);
    edges.dispose();
    p.geom.dispose();
    if (p.at) lines.position.set(...p.at);
    if (p.rz) lines.rotation.z = p.rz;
    g.add(lines);
  }
  g.traverse((o) => { o.renderOrder = order; });
  g.scale.setScalar(SCALE);
  return { group: g, material: mat };
}

export function mountRotation(host: HTMLElement, store: Store, model: ModelSource, notices: Notices): () => void {
  const wrap = el('div', { class: 'figure rotation-figure' });
  const stageEl = el('div', { class: 'gl-stage' });
  const message = el('div', { class: 'figure-notice', role: 'status', hidden: '' });
  const info = el('dl', { class: 'rot-info' });
  const rows = ['rotation', 'arc', 'epsilon', 'gap'] as const;
  const dd: Record<string, HTMLElement> = {};
  const dt: Record<string, HTMLElement> = {};
  for (const r of rows) {
    dt[r] = el('dt');
    dd[r] = el('dd', { 'data-rot': r });
    info.append(dt[r]!, dd[r]!);
  }
  const why = el('p', { class: 'hint rot-why' });
  const form = el('div', { class: 'rot-form' });
  const presetLabel = el('label', { for: 'rot-preset' });
  const preset = el('select', { id: 'rot-preset', class: 'control' });
  preset.append(el('option', { value: '' }, '—'));
  ROTATION_PRESETS.forEach((p, i) => preset.append(el('option', { value: String(i) })));
  const longLabel = el('label', { class: 'check', for: 'rot-long' });
  const longBox = el('input', { type: 'checkbox', id: 'rot-long' });
  const longText = el('span');
  longLabel.append(longBox, longText);
  const pick = (key: 'qa' | 'qb') => {
    const fs = el('fieldset', { class: 'axis-angle' });
    const lg = el('legend');
    fs.append(lg);
    const inputs = ['x', 'y', 'z', '°'].map((n, i) => {
      const id = `${key}-${i}`;
      const lab = el('label', { for: id }, n);
      const inp = el('input', { id, class: 'control', type: 'text', inputmode: 'decimal', size: '4' });
      fs.append(lab, inp);
      return inp;
    });
    const error = el('p', { class: 'field-error', id: `${key}-error`, 'aria-live': 'assertive', 'data-field-error': key });
    fs.append(error);
    inputs.forEach((i) => setAttr(i, 'aria-describedby', `${key}-error`));
    return { key, fs, lg, inputs, error };
  };
  const pickers = [pick('qa'), pick('qb')];
  form.append(presetLabel, preset, ...pickers.map((p) => p.fs), longLabel);
  stageEl.append(message);
  wrap.append(stageEl, info, why, form);
  host.append(wrap);

  const offs: Array<() => void> = [];
  let view: GlView | null = null;
  let messageKey: 'sphere.noWebgl' | 'sphere.lost' | null = null;
  const showMessage = (key: typeof messageKey) => {
    messageKey = key;
    message.hidden = key === null;
    setText(message, key ? tr(model.get().state.lang, key) : '');
  };
  const result = createGlView(stageEl, () => draw(), (lost) => showMessage(lost ? 'sphere.lost' : null));
  let draw = () => {};
  if ('ok' in result) {
    showMessage('sphere.noWebgl');
    wrap.dataset.gl = 'none';
  } else {
    view = result;
    wrap.dataset.gl = 'ok';
    const { scene, camera } = view;
    camera.position.set(0, 1.1, 3.4);
    camera.lookAt(0, 0, 0);
    view.controls.update();
    scene.add(new AmbientLight(0xffffff, 1.2));
    const sun = new DirectionalLight(0xffffff, 2.2);
    sun.position.set(2, 4, 3);
    scene.add(sun);
    // One large object, the three methods overlaid: slerp solid, nlerp and piecewise nlerp as outlines, so
    // a difference of a degree shows as outlines drifting off the solid body (side by side it could not be seen).
    // nlerp's outline is drawn last: with one piece, piecewise nlerp is nlerp and lies under it
    const outlines = [outline(11), outline(10)];
    const solid = plane();
    const planes = [solid.group, ...outlines.map((o) => o.group)];
    const ghostPlane = plane(0.16);
    const ghost = ghostPlane.group;
    scene.add(ghost, ...planes);
    // the colours of the scheme in force, set in place when it changes (the projector's dark palette too)
    offs.push(followScheme(model, (C, scheme) => {
      solid.body.color.setHex(C.slerp);
      solid.body.emissive.setHex(C.slerp);
      solid.grey.color.setHex(C.metal);
      ghostPlane.body.color.setHex(C.ghost);
      ghostPlane.body.emissive.setHex(C.ghost);
      ghostPlane.grey.color.setHex(C.metal);
      outlines[0]!.material.color.setHex(C.nlerp);
      outlines[1]!.material.color.setHex(C.piecewise);
      wrap.dataset.scheme = scheme;
      wrap.dataset.sceneSlerp = `#${solid.body.color.getHexString()}`;
      wrap.dataset.sceneNlerp = `#${outlines[0]!.material.color.getHexString()}`;
      view!.request();
    }));
    draw = () => {
      camera.updateMatrixWorld();
      for (const o of outlines) o.material.resolution.set(view!.canvas.clientWidth, view!.canvas.clientHeight);
      const { state: s, rotation: m, pose } = model.get();
      const poses = [pose.slerp, pose.nlerp, pose.piecewise];
      planes.forEach((p, i) => {
        p.visible = !m.antipodal && (i < 2 || s.subdivision);
        if (p.visible) p.quaternion.fromArray(poses[i]!);
      });
      ghost.visible = !m.antipodal;
      ghost.quaternion.fromArray(m.target);
    };
  }

  // Each orientation is read as a whole: x, y, z and the angle together, on Enter or when the focus leaves
  // its group, never field by field (re-normalising a half-typed axis would change the other fields).
  // A field whose text is still the one shown keeps the state's exact value (display rounding never enters).
  const shown = new Map<HTMLInputElement, string>();
  const lastValue = new Map<string, string>();
  const readPicker = (p: (typeof pickers)[number]) => {
    const s = store.get();
    const L = s.lang;
    const cur = s[p.key];
    if (p.inputs.every((inp) => inp.value === shown.get(inp))) { clearPicker(p); return; }
    const vals: number[] = [];
    for (let k = 0; k < 4; k++) {
      const inp = p.inputs[k]!;
      if (inp.value === shown.get(inp)) { vals.push(cur[k]!); continue; }
      const res = k < 3
        ? checkTyped(L, inp.value, { name: (l) => tr(l, 'field.axisName'), min: -1e6, max: 1e6, example: (l) => fieldNumber(l, 0.6) })
        : checkTyped(L, inp.value, { name: (l) => tr(l, 'field.angleName'), min: -720, max: 720, unit: '°', example: (l) => fieldNumber(l, 90) });
      if (!res.ok) return markPicker(p, [inp], tr(L, res.problem.key, res.problem.vars));
      vals.push(res.value);
    }
    if (Math.hypot(vals[0]!, vals[1]!, vals[2]!) < 1e-9) return markPicker(p, p.inputs.slice(0, 3), tr(L, 'field.zeroAxis'));
    clearPicker(p);
    store.set({ [p.key]: vals } as Partial<State>);
  };
  const markPicker = (p: (typeof pickers)[number], bad: HTMLInputElement[], message: string) => {
    p.inputs.forEach((i) => { if (bad.includes(i)) setAttr(i, 'aria-invalid', 'true'); else i.removeAttribute('aria-invalid'); });
    setText(p.error, message);
  };
  const clearPicker = (p: (typeof pickers)[number]) => {
    p.inputs.forEach((i) => i.removeAttribute('aria-invalid'));
    setText(p.error, '');
  };
  for (const p of pickers) {
    offs.push(
      on<KeyboardEvent>(p.fs, 'keydown', (e) => { if (e.key === 'Enter') { e.preventDefault(); readPicker(p); } }),
      on<FocusEvent>(p.fs, 'focusout', (e) => { if (!p.fs.contains(e.relatedTarget as Node | null)) readPicker(p); }),
    );
  }
  offs.push(
    on(preset, 'change', () => {
      const p = ROTATION_PRESETS[Number(preset.value)];
      if (p) store.set({ qa: p.qa, qb: p.qb });
    }),
    on(longBox, 'change', () => store.set({ longWay: longBox.checked })),
  );

  const render = (d: Model) => {
    const s = d.state;
    const L = s.lang;
    const m = d.rotation;
    setText(presetLabel, tr(L, 'rot.presets'));
    ROTATION_PRESETS.forEach((p, i) => { setText(preset.options[i + 1]!, tr(L, p.key)); });
    const match = ROTATION_PRESETS.findIndex((p) => p.qa.every((v, k) => Math.abs(v - s.qa[k]!) < 1e-9) && p.qb.every((v, k) => Math.abs(v - s.qb[k]!) < 1e-9));
    preset.value = match >= 0 ? String(match) : '';
    setText(longText, tr(L, 'rot.long'));
    longBox.checked = s.longWay;
    pickers.forEach((p) => {
      setText(p.lg, tr(L, p.key === 'qa' ? 'rot.qa' : 'rot.qb'));
      const v = s[p.key];
      // while the reader edits this group, leave it alone; a new value from elsewhere replaces an invalid entry
      const valueKey = v.join(',');
      const changedHere = lastValue.get(p.key) !== valueKey;
      lastValue.set(p.key, valueKey);
      const invalid = p.inputs.some((inp) => inp.hasAttribute('aria-invalid'));
      const editing = p.fs.contains(document.activeElement) && p.inputs.some((inp) => inp.value !== shown.get(inp));
      if (editing && !(invalid && changedHere)) return;
      clearPicker(p);
      p.inputs.forEach((inp, k) => {
        const text = fieldNumber(L, v[k]!, k === 3 ? 3 : 4);
        shown.set(inp, text);
        inp.value = text;
      });
    });
    setText(dt.rotation!, tr(L, 'rot.rotation'));
    setText(dt.arc!, tr(L, 'rot.arc'));
    setText(dt.epsilon!, tr(L, 'rot.epsilon'));
    setText(dt.gap!, tr(L, 'rot.gap'));
    setText(dd.rotation!, degs(L, m.rotation / RAD, 1));
    setText(dd.arc!, degs(L, m.arc / RAD, 1));
    const antipodal = m.antipodal;
    setText(dd.epsilon!, antipodal ? '—' : pct(L, d.rotationConstruction.epsilon));
    setText(dd.gap!, antipodal ? '—' : degs(L, d.pose.gap / RAD, 2));
    if (messageKey) showMessage(messageKey); // in the current language
    why.textContent = antipodal
      ? tr(L, 'rot.antipodal')
      : tr(L, s.longWay ? 'rot.whyLong' : 'rot.why', { rot: degs(L, m.rotation / RAD, 0), arc: degs(L, m.arc / RAD, 0), other: degs(L, 360 - m.rotation / RAD, 0) });
    view?.request();
  };
  render(model.get());
  offs.push(model.subscribe(render));
  return () => { offs.forEach((o) => o()); view?.dispose(); wrap.remove(); };
}
