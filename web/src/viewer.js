// The avatar viewer: a GLB in three.js with orbit controls, its recorded motion played by an
// AnimationMixer (frame scrubber), texture and normal-map toggles, and the quality estimate's
// coverage map painted over the body (same UV layout as the texture). Loading another GLB
// replaces the one shown (a later stage's avatar swapped in). Draws only when something
// changed or the motion plays.
import {
  AnimationMixer, Box3, Clock, Color, DirectionalLight, HemisphereLight, PerspectiveCamera,
  Scene, SRGBColorSpace, Texture, Vector3, WebGLRenderer,
} from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";
import { GLTFLoader } from "three/addons/loaders/GLTFLoader.js";

export const BACKGROUND = 0x1d2329;

export class AvatarViewer {
  /** canvas: the <canvas>; onFrame(frame, frames) is told the shown frame of the motion. */
  constructor(canvas, onFrame = () => {}) {
    this.canvas = canvas;
    this.onFrame = onFrame;
    this.renderer = new WebGLRenderer({ canvas, antialias: true });
    this.renderer.outputColorSpace = SRGBColorSpace;
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.scene = new Scene();
    this.scene.background = new Color(BACKGROUND);
    this.scene.add(new HemisphereLight(0xffffff, 0x445566, 2.2));
    const key = new DirectionalLight(0xffffff, 2.0);
    key.position.set(1.5, 3, 2.5);
    this.scene.add(key);
    this.camera = new PerspectiveCamera(35, 1, 0.05, 50);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.enableDamping = false;
    this.controls.listenToKeyEvents(canvas);  // arrow keys pan while the canvas has focus
    this.controls.addEventListener("change", () => this.invalidate());
    this.clock = new Clock();
    this.root = null;
    this.mixer = null;
    this.action = null;
    this.frames = 0;
    this.fps = 30;
    this.playing = false;
    this.materials = [];
    this.maps = new Map();
    this.textureOn = true;
    this.coverage = null;  // the coverage map (a Texture) once set
    this.coverageOn = false;
    this.dirty = true;
    this.resizer = new ResizeObserver(() => this.resize());
    this.resizer.observe(canvas);
    this.renderer.setAnimationLoop(() => this.tick());
  }

  /** Show the GLB in ``buffer`` (ArrayBuffer) instead of the one shown; resolves with what it
   *  holds. */
  async load(buffer) {
    const gltf = await new GLTFLoader().parseAsync(buffer, "");
    this.clear();
    const root = gltf.scene;
    this.root = root;
    this.scene.add(root);
    root.traverse((node) => {
      if (!node.isMesh) return;
      node.frustumCulled = false;  // skinned: the bind-pose bounds do not follow the motion
      for (const m of [node.material].flat()) {
        this.materials.push(m);
        this.maps.set(m, { map: m.map, normalMap: m.normalMap });
      }
    });
    const clip = gltf.animations[0];
    const box = new Box3();
    if (clip) {
      this.mixer = new AnimationMixer(root);
      this.action = this.mixer.clipAction(clip);
      this.action.play();
      this.action.paused = true;
      const times = clip.tracks[0]?.times ?? [];
      this.frames = times.length;
      this.fps = times.length > 1 ? (times.length - 1) / (times[times.length - 1] - times[0]) : 30;
      const step = Math.max(1, Math.floor(this.frames / 8));
      for (let k = this.frames - 1; k >= 0; k -= step) {
        this.seek(k);
        root.updateMatrixWorld(true);
        box.union(new Box3().setFromObject(root, true));
      }
      this.seek(0);
    } else {
      box.setFromObject(root, true);
    }
    if (!this.home) this.frame(box);  // a swapped-in avatar keeps the view the person has
    this.invalidate();
    return {
      frames: this.frames,
      texture: this.materials.some((m) => this.maps.get(m).map),
      normalMap: this.materials.some((m) => this.maps.get(m).normalMap),
    };
  }

  /** Remove the model shown and free its GPU resources. */
  clear() {
    if (!this.root) return;
    this.scene.remove(this.root);
    this.root.traverse((node) => {
      if (!node.isMesh) return;
      node.geometry.dispose();
      for (const m of [node.material].flat()) {
        const maps = this.maps.get(m) ?? {};
        for (const t of [maps.map, maps.normalMap]) t?.dispose();
        m.dispose();
      }
    });
    this.mixer?.stopAllAction();
    this.root = this.mixer = this.action = null;
    this.frames = 0;
    this.playing = false;
    this.materials = [];
    this.maps = new Map();
    this.invalidate();
  }

  /** Put the camera on the +z side of ``box`` (the body wherever it moves), all of it in view. */
  frame(box) {
    const centre = box.getCenter(new Vector3());
    const size = box.getSize(new Vector3());
    const fov = (this.camera.fov * Math.PI) / 180;
    const distance = (Math.max(size.y, size.x / this.camera.aspect) * 0.6) / Math.tan(fov / 2) + size.z;
    this.camera.position.set(centre.x, centre.y, centre.z + distance);
    this.camera.near = distance / 100;
    this.camera.far = distance * 10;
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(centre);
    this.controls.update();
    this.home = { position: this.camera.position.clone(), target: centre.clone() };
  }

  resetView() {
    if (!this.home) return;
    this.camera.position.copy(this.home.position);
    this.controls.target.copy(this.home.target);
    this.controls.update();
  }

  setTexture(on) {
    this.textureOn = on;
    this.applyMaps();
  }

  /** The coverage map (a PNG ``blob`` in the model's texture layout) to paint over the body
   *  while ``showCoverage(true)``; resolves once it is on the GPU's side. */
  async setCoverage(blob) {
    const bitmap = await createImageBitmap(blob);
    this.coverage?.dispose();
    this.coverage = new Texture(bitmap);
    this.coverage.flipY = false;  // glTF's texture convention, as the avatar's own texture
    this.coverage.colorSpace = SRGBColorSpace;
    this.coverage.needsUpdate = true;
    this.applyMaps();
  }

  showCoverage(on) {
    this.coverageOn = on;
    this.applyMaps();
  }

  /** Each material's colour map: the coverage map while it is shown, else its own texture
   *  (or none when the texture toggle is off). */
  applyMaps() {
    for (const m of this.materials) {
      m.map = this.coverageOn && this.coverage ? this.coverage
        : this.textureOn ? this.maps.get(m).map : null;
      m.needsUpdate = true;
    }
    this.invalidate();
  }

  setNormalMap(on) {
    for (const m of this.materials) {
      m.normalMap = on ? this.maps.get(m).normalMap : null;
      m.needsUpdate = true;
    }
    this.invalidate();
  }

  play(on) {
    if (!this.action) return;
    this.playing = on;
    this.action.paused = !on;
    this.clock.getDelta();
    this.invalidate();
  }

  /** Show frame ``k`` (0 .. frames-1) of the motion. */
  seek(k) {
    if (!this.action) return;
    this.action.time = Math.min(Math.max(k, 0), this.frames - 1) / this.fps;
    this.mixer.update(0);
    this.onFrame(this.currentFrame(), this.frames);
    this.invalidate();
  }

  currentFrame() {
    return this.action ? Math.min(Math.round(this.action.time * this.fps), this.frames - 1) : 0;
  }

  invalidate() {
    this.dirty = true;
  }

  resize() {
    const { clientWidth: w, clientHeight: h } = this.canvas;
    if (!w || !h) return;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.invalidate();
  }

  tick() {
    const dt = this.clock.getDelta();
    if (this.playing && this.mixer) {
      this.mixer.update(dt);
      this.onFrame(this.currentFrame(), this.frames);
      this.dirty = true;
    }
    if (!this.dirty) return;
    this.dirty = false;
    this.renderer.render(this.scene, this.camera);
  }

  dispose() {
    this.renderer.setAnimationLoop(null);
    this.resizer.disconnect();
    this.controls.dispose();
    this.coverage?.dispose();
    this.renderer.dispose();
  }
}
