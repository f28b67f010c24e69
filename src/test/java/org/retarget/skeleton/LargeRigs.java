package org.retarget.skeleton;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.retarget.bvh.BvhWriter;

/**
 * Generated rigs of any size for the tests and measurements of large skeletons (none is committed
 * as a file): a CMU-named humanoid with extra joints hung at random below its hands, feet, spine and
 * head until it has the asked number of joints, every leaf ending in an End Site; or one chain.
 * Motions are smooth sines of a few degrees on every rotation channel, the root walking forward.
 *
 * <p>{@code main(joints, frames, out.bvh [chain])} writes one, e.g. for a peak-memory measurement:
 * {@code java -cp target/classes:target/test-classes org.retarget.skeleton.LargeRigs 1000 100 /tmp/rig1000.bvh}.
 */
public final class LargeRigs {
    private static final List<Channel> ROOT = List.of(Channel.X_POSITION, Channel.Y_POSITION, Channel.Z_POSITION,
            Channel.Z_ROTATION, Channel.X_ROTATION, Channel.Y_ROTATION);
    private static final List<Channel> ZXY = List.of(Channel.Z_ROTATION, Channel.X_ROTATION, Channel.Y_ROTATION);

    private LargeRigs() {
    }

    /** A humanoid of exactly {@code joints} joints (at least 21) plus one End Site per leaf. */
    public static Skeleton humanoid(int joints, long seed) {
        if (joints < 21) {
            throw new IllegalArgumentException("a humanoid has at least 21 joints, asked " + joints);
        }
        Random random = new Random(seed);
        List<double[]> offsets = new ArrayList<>();
        List<String> names = new ArrayList<>();
        List<Integer> parents = new ArrayList<>();
        int hips = add(names, parents, offsets, "Hips", -1, 0, 35, 0);
        int[] legs = new int[2];
        for (int side = 0; side < 2; side++) {
            String s = side == 0 ? "Left" : "Right";
            double x = side == 0 ? 3 : -3;
            int up = add(names, parents, offsets, s + "UpLeg", hips, x, 0, 0);
            int leg = add(names, parents, offsets, s + "Leg", up, 0, -16, 0);
            int foot = add(names, parents, offsets, s + "Foot", leg, 0, -16, 0);
            legs[side] = add(names, parents, offsets, s + "ToeBase", foot, 0, -2, 5);
        }
        int spine = add(names, parents, offsets, "Spine", hips, 0, 5, 0);
        int spine1 = add(names, parents, offsets, "Spine1", spine, 0, 8, 0);
        int neck = add(names, parents, offsets, "Neck", spine1, 0, 6, 0);
        int head = add(names, parents, offsets, "Head", neck, 0, 4, 0);
        int[] hands = new int[2];
        for (int side = 0; side < 2; side++) {
            String s = side == 0 ? "Left" : "Right";
            double x = side == 0 ? 1 : -1;
            int shoulder = add(names, parents, offsets, s + "Shoulder", spine1, 2 * x, 5, 0);
            int arm = add(names, parents, offsets, s + "Arm", shoulder, 5 * x, 0, 0);
            int fore = add(names, parents, offsets, s + "ForeArm", arm, 10 * x, 0, 0);
            hands[side] = add(names, parents, offsets, s + "Hand", fore, 9 * x, 0, 0);
        }
        // extra joints: each hangs below a random earlier extra joint or one of the anchors
        List<Integer> hosts = new ArrayList<>(List.of(hands[0], hands[1], legs[0], legs[1], head, spine1));
        for (int k = names.size(); k < joints; k++) {
            int host = hosts.get(random.nextInt(hosts.size()));
            int v = add(names, parents, offsets, "Extra" + k, host, random.nextDouble() - 0.5,
                    random.nextDouble() - 0.5, random.nextDouble() - 0.5);
            hosts.add(v);
        }
        return build(names, parents, offsets);
    }

    /** One chain of {@code joints} joints, each 1 unit above its parent, ending in an End Site. */
    public static Skeleton chain(int joints) {
        List<double[]> offsets = new ArrayList<>();
        List<String> names = new ArrayList<>();
        List<Integer> parents = new ArrayList<>();
        for (int k = 0; k < joints; k++) {
            add(names, parents, offsets, "Link" + k, k - 1, 0, k == 0 ? 0 : 1, 0);
        }
        return build(names, parents, offsets);
    }

    private static int add(List<String> names, List<Integer> parents, List<double[]> offsets, String name, int parent,
            double x, double y, double z) {
        names.add(name);
        parents.add(parent);
        offsets.add(new double[] {x, y, z});
        return names.size() - 1;
    }

    /** Depth-first order (the skeleton's), an End Site below every leaf. */
    private static Skeleton build(List<String> names, List<Integer> parents, List<double[]> offsets) {
        int n = names.size();
        List<List<Integer>> children = new ArrayList<>();
        for (int v = 0; v < n; v++) {
            children.add(new ArrayList<>());
        }
        for (int v = 1; v < n; v++) {
            children.get(parents.get(v)).add(v);
        }
        Skeleton.Builder b = Skeleton.builder();
        // iterative depth-first walk: deep chains must not overflow the stack
        List<int[]> stack = new ArrayList<>();
        stack.add(new int[] {0, -1});
        while (!stack.isEmpty()) {
            int[] top = stack.remove(stack.size() - 1);
            int v = top[0];
            double[] o = offsets.get(v);
            int index = b.addJoint(names.get(v), top[1], o[0], o[1], o[2], top[1] < 0 ? ROOT : ZXY);
            List<Integer> kids = children.get(v);
            if (kids.isEmpty()) {
                b.addEndSite(index, 0, 1, 0);
            }
            for (int k = kids.size() - 1; k >= 0; k--) {
                stack.add(new int[] {kids.get(k), index});
            }
        }
        return b.build();
    }

    /** {@code frames} frames of smooth motion: every rotation a sine of up to 5°, the root walking along z. */
    public static Motion motion(Skeleton s, int frames, long seed) {
        Random random = new Random(seed);
        int c = s.channelCount();
        double[] amplitude = new double[c];
        double[] phase = new double[c];
        for (int k = 0; k < c; k++) {
            amplitude[k] = Math.toRadians(5 * random.nextDouble());
            phase[k] = 2 * Math.PI * random.nextDouble();
        }
        double[] values = new double[frames * c];
        for (int t = 0; t < frames; t++) {
            for (int v = 0; v < s.vertexCount(); v++) {
                for (int k = 0; k < s.channelCount(v); k++) {
                    int col = s.channelStart(v) + k;
                    Channel ch = s.channel(v, k);
                    double value;
                    if (ch.isRotation()) {
                        value = amplitude[col] * Math.sin(2 * Math.PI * t / 60.0 + phase[col]);
                    } else {
                        value = s.offset(v, ch.axis()) + (ch.axis() == 2 ? 0.5 * t : 0);
                    }
                    values[t * c + col] = value;
                }
            }
        }
        return Motion.ofOwned(s, 1.0 / 30, frames, values);
    }

    /** Writes {@code motion} as a BVH file. */
    public static Path write(Motion motion, Path file) throws IOException {
        try (OutputStream out = Files.newOutputStream(file)) {
            BvhWriter.withDecimals(BvhWriter.DEFAULT_DECIMALS).write(motion, out);
        }
        return file;
    }

    public static void main(String[] args) throws IOException {
        if (args.length < 3) {
            System.err.println("usage: LargeRigs JOINTS FRAMES OUT.bvh [chain]");
            System.exit(2);
        }
        int joints = Integer.parseInt(args[0]);
        int frames = Integer.parseInt(args[1]);
        Skeleton s = args.length > 3 && args[3].equals("chain") ? chain(joints) : humanoid(joints, 1);
        write(motion(s, frames, 2), Path.of(args[2]));
        System.out.println(args[2] + ": " + s.vertexCount() + " vertices, " + frames + " frames");
    }
}
