package org.retarget.skeleton;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;

/**
 * An immutable skeleton: a forest (usually one tree) of vertices, each a BVH joint or an End Site,
 * indexed in depth-first file order so that {@code parent(v) < v}. Vertex {@code v} carries its
 * OFFSET from its parent (the paper's morphology χ(v); for a root, from the origin) and, for joints,
 * its channel layout. End Sites have no channels; they are named {@code <parent>_End} (made unique).
 *
 * <p>Frame rows are laid out joint after joint in vertex order; {@link #channelStart(int)} gives a
 * vertex's first column.
 */
public final class Skeleton {
    private static final Channel[] NO_CHANNELS = new Channel[0];

    private final String[] names;
    private final int[] parents;
    private final double[] offsets;
    private final boolean[] endSite;
    private final Channel[][] channels;
    private final int[] channelStart;
    private final int channelCount;
    private final int[][] children;
    private final TreeDistances tree;
    /** Per vertex, {@link #positionsAddedToOffset}. */
    private final boolean[] addedPositions;
    /** {@link BodyMap#of}'s result, made on first use (a function of this immutable skeleton). */
    volatile BodyMap bodyMap;

    private Skeleton(String[] names, int[] parents, double[] offsets, boolean[] endSite,
            Channel[][] channels, boolean[] addedPositions) {
        this.names = names;
        this.addedPositions = addedPositions;
        this.parents = parents;
        this.offsets = offsets;
        this.endSite = endSite;
        this.channels = channels;
        int n = names.length;
        this.channelStart = new int[n];
        int column = 0;
        for (int v = 0; v < n; v++) {
            channelStart[v] = column;
            column += channels[v].length;
        }
        this.channelCount = column;
        int[] childCounts = new int[n];
        for (int v = 0; v < n; v++) {
            if (parents[v] >= 0) {
                childCounts[parents[v]]++;
            }
        }
        this.children = new int[n][];
        for (int v = 0; v < n; v++) {
            children[v] = new int[childCounts[v]];
            childCounts[v] = 0;
        }
        for (int v = 0; v < n; v++) {
            int p = parents[v];
            if (p >= 0) {
                children[p][childCounts[p]++] = v;
            }
        }
        this.tree = TreeDistances.of(this);
    }

    /** Starts a skeleton; vertices must be added parents first. */
    public static Builder builder() {
        return new Builder();
    }

    public int vertexCount() {
        return names.length;
    }

    /** Number of values in one frame row. */
    public int channelCount() {
        return channelCount;
    }

    public String name(int v) {
        return names[v];
    }

    /** The parent vertex, or -1 for a root. */
    public int parent(int v) {
        return parents[v];
    }

    public boolean isEndSite(int v) {
        return endSite[v];
    }

    /** Component {@code axis} (0, 1, 2) of the OFFSET of {@code v}. */
    public double offset(int v, int axis) {
        return offsets[3 * v + axis];
    }

    /** A copy of all offsets, three per vertex. */
    public double[] offsets() {
        return offsets.clone();
    }

    /** Length of the OFFSET of {@code v}: the bone from its parent, ‖χ(v)‖. */
    public double boneLength(int v) {
        double x = offsets[3 * v];
        double y = offsets[3 * v + 1];
        double z = offsets[3 * v + 2];
        return Math.sqrt(x * x + y * y + z * z);
    }

    public int channelCount(int v) {
        return channels[v].length;
    }

    public Channel channel(int v, int k) {
        return channels[v][k];
    }

    /** A copy of the channel list of {@code v} in file order. */
    public List<Channel> channels(int v) {
        return List.of(channels[v]);
    }

    /** Column of the first channel of {@code v} in a frame row. */
    public int channelStart(int v) {
        return channelStart[v];
    }

    public int childCount(int v) {
        return children[v].length;
    }

    public int child(int v, int k) {
        return children[v][k];
    }

    /** The vertex with this exact name; throws listing the known names if there is none. */
    public int indexOf(String name) {
        for (int v = 0; v < names.length; v++) {
            if (names[v].equals(name)) {
                return v;
            }
        }
        throw new IllegalArgumentException("no joint named \"" + name + "\"; joints are "
                + String.join(", ", jointNames()));
    }

    /** Whether a vertex of this exact name exists. */
    public boolean contains(String name) {
        for (String n : names) {
            if (n.equals(name)) {
                return true;
            }
        }
        return false;
    }

    /** Names of the joints (vertices that are not End Sites), in vertex order. */
    public List<String> jointNames() {
        List<String> result = new ArrayList<>();
        for (int v = 0; v < names.length; v++) {
            if (!endSite[v]) {
                result.add(names[v]);
            }
        }
        return result;
    }

    /** Depths, root distances and lowest common ancestors of this tree, weighted by the bone lengths. */
    public TreeDistances tree() {
        return tree;
    }

    /** The lowest common ancestor of {@code a} and {@code b} (either may be it), or −1 in different trees. */
    public int lowestCommonAncestor(int a, int b) {
        return tree.lowestCommonAncestor(a, b);
    }

    /**
     * The tree path length from {@code ancestor} down to {@code v}: the bone lengths summed from v
     * up; 0 when they are the same vertex, NaN when {@code ancestor} is not above {@code v}.
     */
    public double pathLengthDown(int ancestor, int v) {
        double sum = 0;
        for (int w = v; w != ancestor; w = parents[w]) {
            if (w < 0) {
                return Double.NaN;
            }
            sum += parents[w] < 0 ? 0 : boneLength(w);
        }
        return sum;
    }

    /** The same tree with other offsets (three per vertex, copied). */
    public Skeleton withOffsets(double[] newOffsets) {
        if (newOffsets.length != offsets.length) {
            throw new IllegalArgumentException("expected " + offsets.length + " offset values, was "
                    + newOffsets.length);
        }
        return new Skeleton(names, parents, newOffsets.clone(), endSite, channels, addedPositions);
    }

    /**
     * Whether the BVH file writes vertex {@code v}'s position channels as amounts added to its OFFSET
     * ({@code org.retarget.bvh.PositionReading}) rather than as its translation. The model's channel
     * values are the translation either way ({@link ForwardKinematics} substitutes them); the BVH
     * reader adds the OFFSET to the file's values and the writer subtracts it.
     */
    public boolean positionsAddedToOffset(int v) {
        return addedPositions[v];
    }

    /** The same skeleton with {@link #positionsAddedToOffset} of each vertex as {@code perVertex} says (copied). */
    public Skeleton withPositionsAddedToOffset(boolean[] perVertex) {
        if (perVertex.length != names.length) {
            throw new IllegalArgumentException("expected " + names.length + " flags, was " + perVertex.length);
        }
        return new Skeleton(names, parents, offsets, endSite, channels, perVertex.clone());
    }

    /** Whether {@code other} has the same vertices, names, parents and channel layout. */
    public boolean sameTopology(Skeleton other) {
        return Arrays.equals(names, other.names) && Arrays.equals(parents, other.parents)
                && Arrays.equals(endSite, other.endSite) && Arrays.deepEquals(channels, other.channels);
    }

    /**
     * World positions of posture 0 (all channels zero, offsets only; eq. (1) of the paper), three
     * per vertex.
     */
    public double[] restPositions() {
        double[] x = new double[offsets.length];
        for (int v = 0; v < names.length; v++) {
            int p = parents[v];
            for (int a = 0; a < 3; a++) {
                x[3 * v + a] = (p >= 0 ? x[3 * p + a] : 0) + offsets[3 * v + a];
            }
        }
        return x;
    }

    /**
     * The skeleton's height: the largest extent of the bounding box of posture 0 over the three
     * axes (BVH has no up axis; for a standing rest pose this is the vertical extent).
     */
    public double height() {
        double[] x = restPositions();
        double best = 0;
        for (int a = 0; a < 3; a++) {
            double lo = Double.POSITIVE_INFINITY;
            double hi = Double.NEGATIVE_INFINITY;
            for (int v = 0; v < names.length; v++) {
                lo = Math.min(lo, x[3 * v + a]);
                hi = Math.max(hi, x[3 * v + a]);
            }
            best = Math.max(best, hi - lo);
        }
        return best;
    }

    @Override
    public String toString() {
        return "Skeleton[" + names.length + " vertices, " + channelCount + " channels]";
    }

    /** Collects vertices in depth-first order. */
    public static final class Builder {
        private final List<String> names = new ArrayList<>();
        private final List<Integer> parents = new ArrayList<>();
        private final List<double[]> offsets = new ArrayList<>();
        private final List<Boolean> endSites = new ArrayList<>();
        private final List<Channel[]> channels = new ArrayList<>();

        private Builder() {
        }

        /** Adds a joint; returns its index. {@code parent} is -1 for a root. */
        public int addJoint(String name, int parent, double x, double y, double z, List<Channel> jointChannels) {
            return add(Objects.requireNonNull(name), parent, x, y, z, jointChannels.toArray(NO_CHANNELS), false);
        }

        /** Adds an End Site under {@code parent}, named {@code <parent>_End} (made unique). */
        public int addEndSite(int parent, double x, double y, double z) {
            String base = names.get(parent) + "_End";
            String name = base;
            for (int k = 2; names.contains(name); k++) {
                name = base + k;
            }
            return add(name, parent, x, y, z, NO_CHANNELS, true);
        }

        private int add(String name, int parent, double x, double y, double z, Channel[] ch, boolean end) {
            if (parent >= names.size()) {
                throw new IllegalArgumentException("parent " + parent + " not yet added");
            }
            names.add(name);
            parents.add(parent);
            offsets.add(new double[] {x, y, z});
            endSites.add(end);
            channels.add(ch);
            return names.size() - 1;
        }

        public int size() {
            return names.size();
        }

        public String name(int v) {
            return names.get(v);
        }

        public Skeleton build() {
            int n = names.size();
            if (n == 0) {
                throw new IllegalStateException("a skeleton needs at least one joint");
            }
            int[] p = new int[n];
            double[] o = new double[3 * n];
            boolean[] e = new boolean[n];
            for (int v = 0; v < n; v++) {
                p[v] = parents.get(v);
                System.arraycopy(offsets.get(v), 0, o, 3 * v, 3);
                e[v] = endSites.get(v);
            }
            return new Skeleton(names.toArray(new String[0]), p, o, e, channels.toArray(new Channel[0][]), new boolean[n]);
        }
    }
}
