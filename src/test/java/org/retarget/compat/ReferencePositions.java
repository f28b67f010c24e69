package org.retarget.compat;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.TreeSet;
import org.retarget.bvh.BvhFile;
import org.retarget.bvh.BvhReader;
import org.retarget.skeleton.Channel;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * The reference side of {@code scripts/check-loaders}: reads each BVH with the project's reader and
 * writes what third-party loaders are compared against, as JSON next to the loaders' own output.
 *
 * <p>Usage: {@code ReferencePositions OUTDIR FILE.bvh...}; writes {@code OUTDIR/<file name>.ours.json}
 * with the frame count, frame time, skeleton height, every vertex (joint or End Site) with its
 * parent, and world positions by the project's {@link ForwardKinematics} on a few sample frames
 * (first, second, quarters, last). Vertices are named as loaders can name them: a joint by its
 * name, an End Site {@code <parent>/End} ({@code #k} appended for the k-th further End Site of one
 * parent).
 *
 * <p>Two position sets are written: {@code positions} with the project's semantics (position
 * channels <em>replace</em> the OFFSET component, as in Blender), and {@code positionsAdd} with
 * position channels <em>added</em> to the OFFSET (three.js's {@code BVHLoader}, fairmotion). They
 * differ only on joints whose OFFSET is non-zero where a position channel sits, e.g. every joint of
 * a file with 6 channels on every joint.
 */
public final class ReferencePositions {
    private ReferencePositions() {
    }

    public static void main(String[] args) throws IOException {
        if (args.length < 2) {
            System.err.println("usage: ReferencePositions OUTDIR FILE.bvh...");
            System.exit(2);
        }
        Path outDir = Path.of(args[0]);
        Files.createDirectories(outDir);
        ObjectMapper mapper = new ObjectMapper();
        for (int i = 1; i < args.length; i++) {
            Path file = Path.of(args[i]);
            ObjectNode json = describe(mapper, file, BvhReader.read(file));
            Path out = outDir.resolve(file.getFileName() + ".ours.json");
            mapper.writeValue(out.toFile(), json);
            System.err.println("reference: " + out);
        }
    }

    /** The sample frames: 0, 1, the quarters and the last, distinct and in range. */
    static int[] sampleFrames(int frameCount) {
        TreeSet<Integer> frames = new TreeSet<>();
        int last = frameCount - 1;
        for (int f : new int[] {0, 1, last / 4, last / 2, (3 * last) / 4, last}) {
            if (f >= 0 && f < frameCount) {
                frames.add(f);
            }
        }
        return frames.stream().mapToInt(Integer::intValue).toArray();
    }

    /** Loader-style vertex names: joint names, End Sites as {@code <parent>/End[#k]}. */
    static String[] loaderNames(Skeleton s) {
        String[] names = new String[s.vertexCount()];
        for (int v = 0; v < s.vertexCount(); v++) {
            if (!s.isEndSite(v)) {
                names[v] = s.name(v);
                continue;
            }
            int p = s.parent(v);
            int k = 0;
            for (int c = 0; c < s.childCount(p) && s.child(p, c) != v; c++) {
                if (s.isEndSite(s.child(p, c))) {
                    k++;
                }
            }
            names[v] = s.name(p) + "/End" + (k > 0 ? "#" + k : "");
        }
        return names;
    }

    /**
     * A frame row whose position channels hold OFFSET + value, so that the replacing FK computes
     * the adding reading.
     */
    static double[] addingRow(Skeleton s, double[] row) {
        double[] out = row.clone();
        for (int v = 0; v < s.vertexCount(); v++) {
            for (int k = 0; k < s.channelCount(v); k++) {
                Channel c = s.channel(v, k);
                if (!c.isRotation()) {
                    out[s.channelStart(v) + k] += s.offset(v, c.axis());
                }
            }
        }
        return out;
    }

    private static ObjectNode describe(ObjectMapper mapper, Path file, BvhFile bvh) {
        Motion motion = bvh.motion();
        Skeleton s = motion.skeleton();
        String[] names = loaderNames(s);
        ObjectNode json = mapper.createObjectNode();
        json.put("file", file.toString());
        json.put("frames", motion.frameCount());
        json.put("frameTime", motion.frameTimeSeconds());
        json.put("height", s.height());
        int positionJoints = 0;
        ArrayNode vertices = json.putArray("vertices");
        for (int v = 0; v < s.vertexCount(); v++) {
            ObjectNode vertex = vertices.addObject();
            vertex.put("name", names[v]);
            if (s.parent(v) < 0) {
                vertex.putNull("parent");
            } else {
                vertex.put("parent", names[s.parent(v)]);
            }
            vertex.put("endSite", s.isEndSite(v));
            boolean hasPosition = false;
            for (int k = 0; k < s.channelCount(v); k++) {
                hasPosition |= !s.channel(v, k).isRotation();
            }
            vertex.put("positionChannels", hasPosition);
            if (hasPosition && s.parent(v) >= 0) {
                positionJoints++;
            }
        }
        json.put("nonRootJointsWithPositionChannels", positionJoints);
        int[] frames = sampleFrames(motion.frameCount());
        ArrayNode sample = json.putArray("sampleFrames");
        for (int f : frames) {
            sample.add(f);
        }
        ForwardKinematics fk = new ForwardKinematics(s);
        ArrayNode replace = json.putArray("positions");
        ArrayNode add = json.putArray("positionsAdd");
        double[] row = new double[s.channelCount()];
        for (int f : frames) {
            motion.copyFrame(f, row);
            positions(replace.addArray(), fk.compute(row).positions());
            positions(add.addArray(), fk.compute(addingRow(s, row)).positions());
        }
        return json;
    }

    private static void positions(ArrayNode out, double[] xyz) {
        for (int i = 0; i < xyz.length; i += 3) {
            out.addArray().add(xyz[i]).add(xyz[i + 1]).add(xyz[i + 2]);
        }
    }
}
