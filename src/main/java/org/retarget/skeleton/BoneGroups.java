package org.retarget.skeleton;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Anatomical bone groups ({@code shoulders}, {@code upper-arms}, {@code forearms}, {@code hands},
 * {@code arms}, {@code thighs}, {@code shins}, {@code feet}, {@code legs}, {@code spine},
 * {@code neck}, {@code head}, {@code all}) resolved on a skeleton whatever its joints are called.
 *
 * <p>A <em>bone</em> is named by its lower vertex {@code v}: the segment {@code parent(v) → v}, whose
 * vector is the OFFSET of {@code v}. Scaling a bone scales that OFFSET.
 *
 * <p>The groups are defined in {@code body-parts.tsv} (next to this class) over the landmarks of
 * {@link BodyMap}, the project's one body-part vocabulary: root (vertex 0), chest, head; each arm's
 * clavicle, upper-arm, elbow (the forearm joint), wrist (the hand joint, or the End Site ending the
 * forearm); each leg's hip (thigh joint), knee, ankle. So the clavicle bones run on CMU
 * MotionBuilder-style files {@code LeftShoulder → LeftArm} (the OFFSET of LeftArm), on
 * 3dsMax-style {@code LeftCollar → LeftShoulder}, on Daz {@code lCollar → lShldr}; spine = root →
 * chest, neck = chest → head.
 * A group that finds nothing on a skeleton is <em>unresolved</em> there (an empty list), e.g. hands on
 * a rig whose forearms end in End Sites.
 */
public final class BoneGroups {
    private static final BodyVocabulary TABLE = BodyVocabulary.TABLE;

    /** The group names, in table order. */
    public static final List<String> GROUP_NAMES = List.copyOf(TABLE.groups.keySet());

    private final Skeleton skeleton;
    private final Map<String, List<Integer>> bones;
    private final int armCount;
    private final int legCount;

    private BoneGroups(Skeleton skeleton, Map<String, List<Integer>> bones, int armCount, int legCount) {
        this.skeleton = skeleton;
        this.bones = bones;
        this.armCount = armCount;
        this.legCount = legCount;
    }

    /** Resolves every group on {@code skeleton}. */
    public static BoneGroups of(Skeleton skeleton) {
        Landmarks lm = new Landmarks(skeleton);
        Map<String, List<Integer>> result = new LinkedHashMap<>();
        for (Map.Entry<String, String[]> g : TABLE.groups.entrySet()) {
            boolean[] bone = new boolean[skeleton.vertexCount()];
            evaluate(g.getValue(), lm, result, bone);
            result.put(g.getKey(), ascending(bone));
        }
        return new BoneGroups(skeleton, result, lm.arms.size(), lm.legs.size());
    }

    /** How many arms were found (each from one elbow-like joint). */
    public int armCount() {
        return armCount;
    }

    /** How many legs were found (each from one knee-like joint). */
    public int legCount() {
        return legCount;
    }

    public Skeleton skeleton() {
        return skeleton;
    }

    /**
     * The bones of {@code group} (lower vertices, ascending); empty when the group does not resolve
     * on this skeleton. Throws for a name that is not a group, listing the groups.
     */
    public List<Integer> bones(String group) {
        List<Integer> b = bones.get(group);
        if (b == null) {
            throw new MorphologyException("no bone group named \"" + group + "\"; groups are "
                    + String.join(", ", GROUP_NAMES));
        }
        return b;
    }

    /** The groups with at least one bone here, in table order. */
    public List<String> resolvedNames() {
        List<String> names = new ArrayList<>();
        for (Map.Entry<String, List<Integer>> e : bones.entrySet()) {
            if (!e.getValue().isEmpty()) {
                names.add(e.getKey());
            }
        }
        return names;
    }

    /** A bone as {@code Parent→Child}. */
    public String describe(int bone) {
        int p = skeleton.parent(bone);
        return (p < 0 ? "(origin)" : skeleton.name(p)) + "→" + skeleton.name(bone);
    }

    /** The normalised form of a joint name used by the table's patterns, e.g. {@code LeftForeArm → forearm}. */
    public static String normalise(String name) {
        return BodyMap.normalise(name);
    }

    /** The marked vertices, ascending. */
    private static List<Integer> ascending(boolean[] marked) {
        List<Integer> out = new ArrayList<>();
        for (int v = 0; v < marked.length; v++) {
            if (marked[v]) {
                out.add(v);
            }
        }
        return List.copyOf(out);
    }

    /** Marks the bones (lower vertices) of the group definition {@code def} in {@code out}. */
    private static void evaluate(String[] def, Landmarks lm, Map<String, List<Integer>> done, boolean[] out) {
        switch (def[0]) {
            case "union" -> {
                for (String g : def[1].split(",")) {
                    List<Integer> b = done.get(g.trim());
                    if (b == null) {
                        throw new IllegalStateException("body-parts.tsv: union of " + g + " before it is defined");
                    }
                    for (int v : b) {
                        out[v] = true;
                    }
                }
            }
            case "path" -> {
                for (Map<String, Integer> scope : lm.scopes(def[1], def[2])) {
                    lm.path(scope.get(def[1]), scope.get(def[2]), out);
                }
            }
            case "subtree" -> {
                for (Map<String, Integer> scope : lm.scopes(def[1], def[1])) {
                    lm.subtree(scope.get(def[1]), out);
                }
            }
            default -> throw new IllegalStateException("body-parts.tsv: unknown group kind " + def[0]);
        }
    }

    /** The landmarks of one skeleton as the table's group definitions name them. */
    private static final class Landmarks {
        private static final List<String> BODY = List.of("root", "chest", "head");
        private static final List<String> ARM = List.of("clavicle", "upper-arm", "elbow", "wrist");
        private static final List<String> LEG = List.of("hip", "knee", "ankle");

        private final Skeleton s;
        private final BodyMap map;
        private final List<Map<String, Integer>> arms;
        private final List<Map<String, Integer>> legs;

        Landmarks(Skeleton s) {
            this.s = s;
            this.map = BodyMap.of(s);
            this.arms = map.armLandmarks;
            this.legs = map.legLandmarks;
        }

        /** The scopes (body, every arm, or every leg) in which both landmarks live. */
        List<Map<String, Integer>> scopes(String a, String b) {
            if (BODY.contains(a) && BODY.contains(b)) {
                return List.of(map.bodyLandmarks);
            }
            if (ARM.contains(a) && ARM.contains(b)) {
                return arms;
            }
            if (LEG.contains(a) && LEG.contains(b)) {
                return legs;
            }
            throw new IllegalStateException("body-parts.tsv: landmarks " + a + " and " + b
                    + " are not both of the body, an arm or a leg");
        }

        /** Bones from {@code top} (exclusive) down to {@code bottom} (inclusive); none unless top is above bottom. */
        void path(int top, int bottom, boolean[] out) {
            if (top < 0 || bottom < 0 || !map.isAncestor(top, bottom)) {
                return;
            }
            for (int v = bottom; v != top; v = s.parent(v)) {
                out[v] = true;
            }
        }

        void subtree(int top, boolean[] out) {
            if (top < 0) {
                return;
            }
            for (int v = top + 1; v < s.vertexCount(); v++) {
                if (map.isAncestor(top, v)) {
                    out[v] = true;
                }
            }
        }
    }
}
