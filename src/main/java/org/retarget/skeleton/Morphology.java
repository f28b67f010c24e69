package org.retarget.skeleton;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.regex.Pattern;

/**
 * A target morphology χ̂ for a source skeleton: the source tree with other offsets. A <em>bone</em> is
 * identified by its child vertex {@code v}: the segment from {@code parent(v)} to {@code v}, whose
 * vector is the OFFSET χ(v). Scaling a bone by {@code f} multiplies χ(v) by {@code f} (direction
 * kept). The root's OFFSET is a placement, not a bone, and is never changed here.
 *
 * <p>Position channels replace the OFFSET (see {@link ForwardKinematics}); a non-root joint with
 * position channels therefore carries its bone in the motion too. {@link #factor(int)} is the length
 * ratio of each bone, by which such channel values are scaled when a motion is moved to the target
 * (see {@code pipeline.AngleTransfer}).
 *
 * <p>Across rigs ({@link #onto}) the target is another character's skeleton, with its own tree, and a
 * {@link Correspondence} says which source vertex each target vertex stands for; {@code --scale}
 * edits then apply to the character's bones. For one tree the correspondence is the identity.
 *
 * <p>Immutable; every edit returns a new instance.
 */
public final class Morphology {
    private static final String JOINT_PREFIX = "joint:";
    private static final String GROUP_PREFIX = "group:";

    private final Skeleton source;
    private final Skeleton target;
    private final double[] factors;
    /** Null for one tree (the identity). */
    private final Correspondence correspondence;

    private Morphology(Skeleton source, Skeleton target, double[] factors, Correspondence correspondence) {
        this.source = source;
        this.target = target;
        this.factors = factors;
        this.correspondence = correspondence;
    }

    /** The unchanged morphology of {@code source}. */
    public static Morphology identity(Skeleton source) {
        double[] f = new double[source.vertexCount()];
        Arrays.fill(f, 1.0);
        return new Morphology(source, source, f, null);
    }

    /**
     * The morphology of another character: {@code map.target()}, a skeleton of its own tree, whose
     * vertices stand for the source's as {@code map} says (factors 1: they describe one tree); for
     * the identity correspondence of one tree, the target's offsets on it ({@link #withOffsetsOf}).
     */
    public static Morphology onto(Correspondence map) {
        if (map.mappedCount() < 2) {
            throw new MorphologyException("only " + map.mappedCount() + " of the character's "
                    + map.target().vertexCount() + " joints and End Sites correspond to the clip's: is it a humanoid"
                    + " rig?");
        }
        if (map.isIdentity()) {
            // the same tree: the target's offsets on the source tree
            return identity(map.source()).withOffsetsOf(map.target(), "the target skeleton");
        }
        double[] f = new double[map.target().vertexCount()];
        Arrays.fill(f, 1.0);
        return new Morphology(map.source(), map.target(), f, map);
    }

    /** Whether the target is another rig (its own tree), not the source tree with other offsets. */
    public boolean acrossRigs() {
        return correspondence != null;
    }

    /** Which source vertex each target vertex stands for (the identity for one tree). */
    public Correspondence correspondence() {
        return correspondence != null ? correspondence : Correspondence.identity(source);
    }

    public Skeleton source() {
        return source;
    }

    /** The source tree with the target offsets. */
    public Skeleton target() {
        return target;
    }

    /**
     * The length ratio ‖χ̂(v)‖ / ‖χ(v)‖ of the bone ending at {@code v}: the product of the applied
     * factors for {@link #scaled} edits; for {@link #withOffsetsOf}, the ratio of lengths (1 where
     * the source bone has length zero). 1 for a root.
     */
    public double factor(int v) {
        return factors[v];
    }

    /** Whether any offset differs from the source's. */
    public boolean changesAnything() {
        return !Arrays.equals(source.offsets(), target.offsets());
    }

    /** Applies the edits in order to the target's bones; each multiplies the current length of its bones. */
    public Morphology scaled(List<MorphologySpec> specs) {
        double[] offsets = target.offsets();
        double[] f = factors.clone();
        for (MorphologySpec spec : specs) {
            for (int v : bones(spec.name())) {
                for (int a = 0; a < 3; a++) {
                    offsets[3 * v + a] *= spec.factor();
                }
                f[v] *= spec.factor();
            }
        }
        Skeleton scaled = target.withOffsets(offsets);
        return new Morphology(source, scaled, f, correspondence == null ? null : correspondence.withTarget(scaled));
    }

    /**
     * This morphology of one tree with the bone ending at {@code v} as {@code other} (of the same
     * source) has it, offset and factor: the edits since {@code other} undone on that bone.
     */
    public Morphology withBoneOf(Morphology other, int v) {
        if (correspondence != null || other.correspondence != null || other.source != source) {
            throw new IllegalStateException("withBoneOf is for morphologies of one source tree");
        }
        double[] offsets = target.offsets();
        double[] f = factors.clone();
        for (int a = 0; a < 3; a++) {
            offsets[3 * v + a] = other.target.offset(v, a);
        }
        f[v] = other.factors[v];
        return new Morphology(source, target.withOffsets(offsets), f, null);
    }

    /**
     * Takes every offset from {@code other}: vertex by vertex when it is the same tree
     * ({@link Skeleton#sameTopology}), else matched by vertex name (End Sites by their generated
     * names {@code <parent>_End}); {@code other} may have extra joints. Fails naming the vertices
     * {@code other} lacks, or those whose parent differs.
     */
    public Morphology withOffsetsOf(Skeleton other, String otherName) {
        if (correspondence != null) {
            throw new IllegalStateException("withOffsetsOf is for one tree");
        }
        List<String> missing = new ArrayList<>();
        List<String> reparented = new ArrayList<>();
        double[] offsets = target.offsets();
        double[] f = factors.clone();
        // the same tree (names, parents, channels): vertex by vertex, so repeated names cannot mislead
        boolean sameTree = source.sameTopology(other);
        for (int v = 0; v < source.vertexCount(); v++) {
            String name = source.name(v);
            if (!sameTree && !other.contains(name)) {
                missing.add(name);
                continue;
            }
            int w = sameTree ? v : other.indexOf(name);
            int p = source.parent(v);
            int q = other.parent(w);
            String parentHere = p < 0 ? "(root)" : source.name(p);
            String parentThere = q < 0 ? "(root)" : other.name(q);
            if (!parentHere.equals(parentThere)) {
                reparented.add(name + " (parent " + parentHere + " here, " + parentThere + " there)");
                continue;
            }
            if (p < 0) {
                continue;
            }
            double before = source.boneLength(v);
            for (int a = 0; a < 3; a++) {
                offsets[3 * v + a] = other.offset(w, a);
            }
            double after = other.boneLength(w);
            f[v] = before > 0 ? after / before : 1.0;
        }
        if (!missing.isEmpty()) {
            throw new MorphologyException(otherName + " lacks " + missing.size() + " of the "
                    + source.vertexCount() + " joints and End Sites: " + String.join(", ", missing));
        }
        if (!reparented.isEmpty()) {
            throw new MorphologyException(otherName + " has another tree: " + String.join(", ", reparented));
        }
        return new Morphology(source, target.withOffsets(offsets), f, null);
    }

    /**
     * The bones (child vertices) a NAME of a {@link MorphologySpec} denotes on the target skeleton (for
     * one tree the source's names and tree), in vertex order; fails listing the joints and groups that exist.
     */
    public List<Integer> bones(String name) {
        if (name.startsWith(JOINT_PREFIX) && isJoint(name.substring(JOINT_PREFIX.length()))) {
            return bonesStartingAt(name.substring(JOINT_PREFIX.length()));
        }
        if (name.startsWith(GROUP_PREFIX) && BoneGroups.GROUP_NAMES.contains(name.substring(GROUP_PREFIX.length()))) {
            return groupBones(name.substring(GROUP_PREFIX.length()));
        }
        if (name.startsWith(JOINT_PREFIX)) {
            throw unknown("no joint named \"" + name.substring(JOINT_PREFIX.length()) + "\"");
        }
        if (name.startsWith(GROUP_PREFIX)) {
            throw unknown("no bone group named \"" + name.substring(GROUP_PREFIX.length()) + "\"");
        }
        boolean isJoint = isJoint(name);
        boolean isGroup = BoneGroups.GROUP_NAMES.contains(name);
        if (isJoint && isGroup) {
            List<Integer> asJoint = bonesStartingAt(name);
            if (!asJoint.equals(BoneGroups.of(target).bones(name))) {
                throw new MorphologyException("\"" + name + "\" is both a joint and a bone group; write "
                        + JOINT_PREFIX + name + " or " + GROUP_PREFIX + name);
            }
            return asJoint;
        }
        if (isJoint) {
            return bonesStartingAt(name);
        }
        if (isGroup) {
            return groupBones(name);
        }
        if (target.contains(name)) {
            int end = target.indexOf(name);
            throw new MorphologyException("\"" + name + "\" is an End Site: no bone starts at it; the bone "
                    + target.name(target.parent(end)) + "→" + name + " starts at " + target.name(target.parent(end)));
        }
        if (isGlob(name)) {
            Pattern p = globPattern(name);
            Set<Integer> bones = new LinkedHashSet<>();
            for (int v = 0; v < target.vertexCount(); v++) {
                if (!target.isEndSite(v) && p.matcher(target.name(v)).matches()) {
                    bones.addAll(bonesStartingAt(target.name(v)));
                }
            }
            if (bones.isEmpty()) {
                throw unknown("no joint matches the pattern \"" + name + "\"");
            }
            List<Integer> sorted = new ArrayList<>(bones);
            sorted.sort(null);
            return sorted;
        }
        throw unknown("no joint or bone group named \"" + name + "\"");
    }

    private boolean isJoint(String name) {
        return target.contains(name) && !target.isEndSite(target.indexOf(name));
    }

    private List<Integer> bonesStartingAt(String joint) {
        int j = target.indexOf(joint);
        List<Integer> bones = new ArrayList<>();
        for (int k = 0; k < target.childCount(j); k++) {
            bones.add(target.child(j, k));
        }
        return bones;
    }

    private List<Integer> groupBones(String group) {
        BoneGroups groups = BoneGroups.of(target);
        List<Integer> bones = groups.bones(group);
        if (bones.isEmpty()) {
            throw new MorphologyException("the bone group \"" + group + "\" does not resolve on this skeleton;"
                    + " groups that do: " + String.join(", ", groups.resolvedNames()) + "; joints are "
                    + String.join(", ", target.jointNames()));
        }
        return bones;
    }

    private MorphologyException unknown(String why) {
        return new MorphologyException(why + "; joints are "
                + String.join(", ", target.jointNames()) + "; bone groups are "
                + String.join(", ", BoneGroups.GROUP_NAMES) + " (resolving here: "
                + String.join(", ", BoneGroups.of(target).resolvedNames()) + ")");
    }

    static boolean isGlob(String name) {
        return name.indexOf('*') >= 0 || name.indexOf('?') >= 0 || name.indexOf('[') >= 0;
    }

    /** {@code *} any run, {@code ?} one character, {@code [..]} a character class; the rest literal. */
    static Pattern globPattern(String glob) {
        StringBuilder re = new StringBuilder();
        StringBuilder literal = new StringBuilder();
        for (int i = 0; i < glob.length(); i++) {
            char c = glob.charAt(i);
            int close = c == '[' ? glob.indexOf(']', i + 2) : -1;
            if (c == '*' || c == '?' || close > 0) {
                if (literal.length() > 0) {
                    re.append(Pattern.quote(literal.toString()));
                    literal.setLength(0);
                }
                if (c == '*') {
                    re.append(".*");
                } else if (c == '?') {
                    re.append('.');
                } else {
                    String body = glob.substring(i + 1, close);
                    re.append('[');
                    if (body.startsWith("!")) {
                        re.append('^');
                        body = body.substring(1);
                    }
                    re.append(body.replace("\\", "\\\\").replace("[", "\\["));
                    re.append(']');
                    i = close;
                }
            } else {
                literal.append(c);
            }
        }
        if (literal.length() > 0) {
            re.append(Pattern.quote(literal.toString()));
        }
        return Pattern.compile(re.toString());
    }
}
