// Load a Delta GLB (the `web` preset: meshopt geometry, KTX2 textures) and play its animation;
// or a Delta .vrm (VRM 1.0), read by three-vrm.
import * as THREE from "three";
import { VRMLoaderPlugin } from "@pixiv/three-vrm";
import { GLTFLoader } from "three/addons/loaders/GLTFLoader.js";
import { KTX2Loader } from "three/addons/loaders/KTX2Loader.js";
import { MeshoptDecoder } from "three/addons/libs/meshopt_decoder.module.js";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";

const status = document.getElementById("status");
const src = new URLSearchParams(location.search).get("src") || "avatar-web.glb";

const renderer = new THREE.WebGLRenderer({ antialias: true });
renderer.setPixelRatio(window.devicePixelRatio);
renderer.setSize(window.innerWidth, window.innerHeight);
document.body.appendChild(renderer.domElement);

const scene = new THREE.Scene();
scene.add(new THREE.HemisphereLight(0xffffff, 0x444444, 2.0));
const sun = new THREE.DirectionalLight(0xffffff, 2.0);
sun.position.set(1, 3, 2);
scene.add(sun, new THREE.GridHelper(4, 8, 0x666666, 0x444444));

// Delta's avatars stand on y = 0 at the origin, facing +Z, in metres
const camera = new THREE.PerspectiveCamera(35, window.innerWidth / window.innerHeight, 0.05, 50);
camera.position.set(0, 1.0, 3.5);
const controls = new OrbitControls(camera, renderer.domElement);
controls.target.set(0, 0.9, 0);
controls.update();

const ktx2 = new KTX2Loader()
  .setTranscoderPath("../../web/node_modules/three/examples/jsm/libs/basis/")
  .detectSupport(renderer);
const loader = new GLTFLoader().setKTX2Loader(ktx2).setMeshoptDecoder(MeshoptDecoder);
loader.register((parser) => new VRMLoaderPlugin(parser));  // no effect on a plain GLB

const clock = new THREE.Clock();
let mixer = null;
let vrm = null;

loader.load(src, (gltf) => {
  scene.add(gltf.scene);
  let bones = 0, vertices = 0, textures = 0;
  gltf.scene.traverse((o) => {
    if (o.isBone) bones += 1;
    if (o.isSkinnedMesh) {
      vertices += o.geometry.attributes.position.count;
      for (const map of ["map", "normalMap"]) if (o.material[map]) textures += 1;
    }
  });
  if (gltf.animations.length) {
    mixer = new THREE.AnimationMixer(gltf.scene);
    mixer.clipAction(gltf.animations[0]).play();
  }
  const box = new THREE.Box3().setFromObject(gltf.scene);
  status.textContent = `${src}: ${bones} bones, ${vertices} vertices, ${textures} textures`;
  // read by the headless-browser tests
  window.avatarLoaded = { bones, vertices, textures, animations: gltf.animations.length,
                          minY: box.min.y, maxY: box.max.y };
  vrm = gltf.userData.vrm || null;
  if (vrm) {
    const humanBones = Object.keys(vrm.humanoid.humanBones)
      .filter((name) => vrm.humanoid.getRawBoneNode(name));
    status.textContent += `; VRM ${vrm.meta.metaVersion}: ${vrm.meta.name}, ` +
      `${humanBones.length} humanoid bones`;
    window.avatarLoaded.vrm = { metaVersion: vrm.meta.metaVersion, name: vrm.meta.name,
                                authors: vrm.meta.authors, humanBones };
  }
}, undefined, (error) => {
  status.textContent = `could not load ${src}: ${error.message || error}`;
  window.avatarLoaded = { error: String(error.message || error) };
});

renderer.setAnimationLoop(() => {
  const dt = clock.getDelta();
  if (mixer) mixer.update(dt);
  if (vrm) vrm.update(dt);
  renderer.render(scene, camera);
});
window.addEventListener("resize", () => {
  camera.aspect = window.innerWidth / window.innerHeight;
  camera.updateProjectionMatrix();
  renderer.setSize(window.innerWidth, window.innerHeight);
});
