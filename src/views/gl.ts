/**
 * What the two WebGL views share: a WebGL2 check that never throws (no context means a message, not an
 * exception), render on demand, a resize observer, a capped pixel ratio, context loss and restore, and
 * a dispose that frees everything it made.
 */
import { PerspectiveCamera, Scene, WebGLRenderer, type Object3D } from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { el, on } from '../ui/dom';

export interface GlView {
  renderer: WebGLRenderer;
  scene: Scene;
  camera: PerspectiveCamera;
  controls: OrbitControls;
  canvas: HTMLCanvasElement;
  overlay: HTMLElement;
  /** Ask for one render at the next animation frame (coalesced). */
  request(): void;
  dispose(): void;
}

export type GlFailure = { ok: false; reason: 'no-webgl' };

/** What the last dispose left in its renderer's memory counters (a test checks they return to zero). */
export const glStats: { afterDispose: { geometries: number; textures: number } | null } = { afterDispose: null };

/**
 * Renderers that draw WebGL on the CPU (a blocklisted or absent GPU, a virtual machine, a remote desktop):
 * SwiftShader (Chromium), llvmpipe and softpipe (Mesa), WARP ("Microsoft Basic Render Driver").
 */
const SOFTWARE_GL = /swiftshader|llvmpipe|softpipe|software|basic render driver/i;
/** What a browser that masks the renderer's name says instead. */
const MASKED = /^(webkit webgl|mozilla|generic renderer)?$/i;
let probed: { ok: true; software: boolean } | null = null;

/**
 * Whether this browser can give us a WebGL2 context, and whether it draws on the CPU; asks without creating a
 * renderer. The renderer's name is RENDERER (unmasked in current browsers); WEBGL_debug_renderer_info is
 * asked only where that is masked. A success is remembered; a refusal is asked again at the next mount (a
 * passing GPU reset or too many contexts must not turn the 3-D views off until the page is reloaded).
 */
function probeWebgl2(): { ok: boolean; software: boolean } {
  if (probed) return probed;
  try {
    const c = document.createElement('canvas');
    const gl = c.getContext('webgl2');
    if (!gl) return { ok: false, software: false };
    let name = String(gl.getParameter(gl.RENDERER) ?? '');
    if (MASKED.test(name.trim())) {
      const info = gl.getExtension('WEBGL_debug_renderer_info');
      if (info) name = String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL) ?? name);
    }
    gl.getExtension('WEBGL_lose_context')?.loseContext();
    return (probed = { ok: true, software: SOFTWARE_GL.test(name) });
  } catch {
    return { ok: false, software: false };
  }
}

/** Whether this browser can give us a WebGL2 context. */
export const webgl2Available = (): boolean => probeWebgl2().ok;

/**
 * createGlView(host, draw, onLost): a canvas in host with a scene, a camera and OrbitControls. draw() is
 * called before each render (update what changed there); onLost(lost) is told when the context goes away.
 */
export function createGlView(
  host: HTMLElement, draw: () => void, onLost: (lost: boolean) => void,
): GlView | GlFailure {
  if (!webgl2Available()) return { ok: false, reason: 'no-webgl' };
  const canvas = el('canvas', { class: 'gl-canvas' });
  const overlay = el('div', { class: 'gl-overlay', 'aria-hidden': 'true' });
  host.append(canvas, overlay);
  // Multisampling costs a software renderer four times the fill of every frame, which on a classroom PC
  // without a usable GPU makes a drag stutter (on this project's 2-core test machine it halved the sphere's
  // frame rate): there the edges go without it. Any GPU keeps it.
  const antialias = !probeWebgl2().software;
  canvas.dataset.antialias = String(antialias);
  const context = canvas.getContext('webgl2', { antialias, alpha: true });
  if (!context) {
    canvas.remove();
    overlay.remove();
    return { ok: false, reason: 'no-webgl' };
  }
  const renderer = new WebGLRenderer({ canvas, context, antialias, alpha: true });
  renderer.setPixelRatio(Math.min(2, window.devicePixelRatio || 1));
  const scene = new Scene();
  const camera = new PerspectiveCamera(38, 1, 0.1, 50);
  camera.position.set(2.2, 1.6, 3.1);
  camera.lookAt(0, 0, 0);
  const controls = new OrbitControls(camera, canvas);
  controls.enableDamping = false;
  controls.enablePan = false;
  controls.minDistance = 2;
  controls.maxDistance = 9;
  let frame = 0;
  let lost = false;
  const render = () => {
    frame = 0;
    if (lost) return;
    draw();
    renderer.render(scene, camera);
  };
  const request = () => { if (!frame) frame = requestAnimationFrame(render); };
  const resize = () => {
    const w = Math.max(1, host.clientWidth);
    const h = Math.max(1, host.clientHeight);
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    request();
  };
  const ro = new ResizeObserver(resize);
  ro.observe(host);
  resize();
  const offs = [
    on(canvas, 'webglcontextlost', (e) => { e.preventDefault(); lost = true; onLost(true); }),
    on(canvas, 'webglcontextrestored', () => { lost = false; onLost(false); request(); }),
    // issue 15: printing asks for a frame now, so it can copy the canvas before the buffer is cleared
    // issue 11: an export asks for a frame at a given pixel ratio ({ detail: { pixelRatio } }; 0 restores the
    // screen's), so a snapshot for a slide is sharp; the caller copies the canvas before returning
    on(canvas, 'render-now', (e) => {
      const r = (e as CustomEvent<{ pixelRatio?: number } | null>).detail?.pixelRatio;
      if (r !== undefined) {
        renderer.setPixelRatio(r > 0 ? r : Math.min(2, window.devicePixelRatio || 1));
        renderer.setSize(Math.max(1, host.clientWidth), Math.max(1, host.clientHeight), false);
      }
      cancelAnimationFrame(frame);
      render();
    }),
  ];
  // OrbitControls is a three.js EventDispatcher, not a DOM EventTarget.
  controls.addEventListener('change', request);
  return {
    renderer, scene, camera, controls, canvas, overlay, request,
    dispose() {
      cancelAnimationFrame(frame);
      ro.disconnect();
      offs.forEach((o) => o());
      controls.removeEventListener('change', request);
      controls.dispose();
      disposeTree(scene);
      glStats.afterDispose = { ...renderer.info.memory };
      renderer.dispose();
      // dispose() frees three.js's resources but leaves the context alive until garbage collection, and
      // Chromium keeps only 16: lose it now, so switching tabs never piles contexts up.
      renderer.forceContextLoss();
      canvas.remove();
      overlay.remove();
    },
  };
}

/** Free the geometry and material of every object below root. */
export function disposeTree(root: Object3D): void {
  root.traverse((o) => {
    const m = o as Object3D & { geometry?: { dispose(): void }; material?: { dispose(): void } | Array<{ dispose(): void }> };
    m.geometry?.dispose();
    if (Array.isArray(m.material)) m.material.forEach((x) => x.dispose());
    else m.material?.dispose();
  });
}

/** An HTML label for a 3-D point, in the overlay; the view positions it on each render. */
export function makeLabel(overlay: HTMLElement, text: string, cls: string): HTMLElement {
  const l = el('span', { class: `gl-label ${cls}` }, text);
  overlay.append(l);
  return l;
}
