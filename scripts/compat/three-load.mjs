// Loads a BVH with three.js's BVHLoader under Node (no browser: the loader only parses text) and
// writes what scripts/compat/compare.py compares with our FK.
// usage: node three-load.mjs FILE.bvh REFERENCE.ours.json OUT.json   (run from the folder whose
// node_modules holds three; scripts/check-loaders copies it there)
// World positions come from three.js itself: the clip is played by an AnimationMixer at each
// sample frame's time and every Bone's world position read after updateMatrixWorld.
import { readFileSync, writeFileSync } from 'node:fs';
import { AnimationMixer, LoopOnce, Vector3 } from 'three';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';

const [file, refPath, outPath] = process.argv.slice(2);
const ref = JSON.parse(readFileSync(refPath, 'utf8'));
const version = JSON.parse(readFileSync(new URL('./node_modules/three/package.json', import.meta.url), 'utf8')).version;
const out = { loader: 'three.js ' + version, fk: 'library', ok: false, messages: [] };

// the loader reports problems with console.error/warn and goes on: keep them
for (const level of ['error', 'warn']) {
	console[level] = (...args) => out.messages.push(level + ': ' + args.join(' '));
}

try {
	const text = readFileSync(file, 'utf8');
	const { skeleton, clip } = new BVHLoader().parse(text);
	const bones = skeleton.bones;
	const root = bones[0];
	// before anything plays, a bone's position is its OFFSET
	const restPositions = new Map(bones.map((b) => [b.name, b.position.clone()]));
	// names: End Sites are bones named ENDSITE; give them the loader-style name <parent>/End[#k]
	const names = bones.map(() => null);
	const index = new Map(bones.map((b, i) => [b, i]));
	bones.forEach((b, i) => {
		if (b.name !== 'ENDSITE' || b.children.length > 0) {
			names[i] = b.name;
		}
	});
	bones.forEach((b, i) => {
		if (names[i] === null) {
			const siblings = b.parent.children.filter((c) => c.name === 'ENDSITE' && c.children.length === 0);
			const k = siblings.indexOf(b);
			names[i] = names[index.get(b.parent)] + '/End' + (k > 0 ? '#' + k : '');
		}
	});
	out.vertices = bones.map((b, i) => ({
		name: names[i],
		parent: b.parent && index.has(b.parent) ? names[index.get(b.parent)] : null,
		endSite: b.name === 'ENDSITE' && b.children.length === 0,
	}));
	const times = clip.tracks.length > 0 ? clip.tracks[0].times : [];
	out.frames = times.length;
	out.frameTime = times.length > 1 ? times[1] - times[0] : null;
	out.duration = clip.duration;
	const mixer = new AnimationMixer(root);
	const action = mixer.clipAction(clip);
	action.setLoop(LoopOnce, 1);
	action.clampWhenFinished = true;
	const p = new Vector3();
	const pose = (f) => {
		// a once-played action that reached its end is paused: start it afresh for every frame;
		// the loader's own key time of frame f, so the mixer lands on the key, not between two
		action.reset().play();
		mixer.setTime(f < times.length ? times[f] : f * ref.frameTime);
		root.updateMatrixWorld(true);
		return bones.map((b) => b.getWorldPosition(p).toArray());
	};
	out.positions = ref.sampleFrames.map(pose);
	// the workaround for files written with the replacing reading (ours, Blender's): subtract the
	// rest position (= OFFSET) from the position track of every bone that has position channels
	// in the file (taken from our reference), then play again
	const byName = new Map(ref.vertices.map((v) => [v.name, v]));
	let fixed = 0;
	for (const track of clip.tracks) {
		const bone = track.name.slice(0, track.name.lastIndexOf('.'));
		const v = byName.get(bone);
		if (track.name.endsWith('.position') && v && v.positionChannels) {
			const rest = restPositions.get(bone);
			for (let i = 0; i < track.values.length; i += 3) {
				track.values[i] -= rest.x;
				track.values[i + 1] -= rest.y;
				track.values[i + 2] -= rest.z;
			}
			fixed++;
		}
	}
	if (fixed > 0) {
		out.positionsFixedUp = ref.sampleFrames.map(pose);
	}
	out.ok = true;
} catch (e) {
	out.error = String(e && e.stack ? e.stack.split('\n').slice(0, 3).join(' | ') : e);
}
writeFileSync(outPath, JSON.stringify(out));
