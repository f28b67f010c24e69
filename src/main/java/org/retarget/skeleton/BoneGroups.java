package org.retarget.skeleton;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.regex.Pattern;

/**
 * Anatomical bone groups ({@code shoulders}, {@code upper-arms}, {@code forearms}, {@code hands},
 * {@code arms}, {@code thighs}, {@code shins}, {@code feet}, {@code legs}, {@code spine},
 * {@code neck}, {@code head}, {@code all}) resolved on a skeleton whatever its joints are called.
 *
 * <p>A <em>bone</em> is named by its lower vertex {@code v}: the segment {@code parent(v) → v}, whose
 * vector is the OFFSET of {@code v}. Scaling a bone scales that OFFSET.
 *
 * <p>The resolution is data-driven by {@code bone-groups.tsv} (next to this class): names are
 * normalised (namespace, sides and rig prefixes dropped: {@code mixamorig:LeftForeArm},
 * {@code CC_Base_L_Forearm}, {@code lForearmBend}, {@code l_low_arm} all give a forearm-like name),
 * and only each limb's <em>middle</em> joint is found by name: the elbow and the knee, the topmost
 * joints matching the table's patterns. The rest follows from the tree:
 * <ul>
 * <li>upper-arm (shoulder joint) = the elbow's parent, walking up past twist/roll helpers and
 *     joints of the same stem ({@code upperleg01 → upperleg02}); hip likewise from the knee;</li>
 * <li>wrist = below the elbow, the child matching the wrist pattern, else through same-stem and
 *     helper joints to the first other joint (or End Site); ankle likewise below the knee;</li>
 * <li>clavicle = the top of the chain of single-child joints above the shoulder joint, so the
 *     clavicle bones run from there to the shoulder joint: on CMU MotionBuilder-style files
 *     {@code LeftShoulder → LeftArm} (the OFFSET of LeftArm), on 3dsMax-style
 *     {@code LeftCollar → LeftShoulder}, on Daz {@code lCollar → lShldr}; none when the arm leaves
 *     the torso directly;</li>
 * <li>chest = the lowest common ancestor of the arms' tops; head = the topmost joint matching the
 *     head pattern; spine = root → chest, neck = chest → head.</li>
 * </ul>
 * A group that finds nothing on a skeleton is <em>unresolved</em> there (an empty list), e.g. hands on
 * a rig whose forearms end in End Sites.
 */
public final class BoneGroups {
    private static final Table TABLE = Table.load();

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
            Set<Integer> set = new TreeSet<>();
            evaluate(g.getValue(), lm, result, set);
            result.put(g.getKey(), List.copyOf(set));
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
        return String.join("", tokens(name));
    }

    private static List<String> tokens(String name) {
        String s = name.substring(name.lastIndexOf(':') + 1);
        List<String> tokens = new ArrayList<>();
        for (String part : s.split("[^A-Za-z0-9]+")) {
            for (String t : part.split("(?<=[a-z0-9])(?=[A-Z])|(?<=[A-Z])(?=[A-Z][a-z])")) {
                String lower = t.toLowerCase(Locale.ROOT);
                if (!lower.isEmpty() && !TABLE.drop.contains(lower)) {
                    tokens.add(lower);
                }
            }
        }
        return tokens;
    }

    private static void evaluate(String[] def, Landmarks lm, Map<String, List<Integer>> done, Set<Integer> out) {
        switch (def[0]) {
            case "union" -> {
                for (String g : def[1].split(",")) {
                    List<Integer> b = done.get(g.trim());
                    if (b == null) {
                        throw new IllegalStateException("bone-groups.tsv: union of " + g + " before it is defined");
                    }
                    out.addAll(b);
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
            default -> throw new IllegalStateException("bone-groups.tsv: unknown group kind " + def[0]);
        }
    }

    /** The landmark joints found on one skeleton: the body's, each arm's and each leg's. */
    private static final class Landmarks {
        private static final List<String> BODY = List.of("root", "chest", "head");
        private static final List<String> ARM = List.of("clavicle", "upper-arm", "elbow", "wrist");
        private static final List<String> LEG = List.of("hip", "knee", "ankle");

        private final Skeleton s;
        private final List<List<String>> tokens = new ArrayList<>();
        private final String[] normal;
        private final Map<String, Integer> body = new LinkedHashMap<>();
        private final List<Map<String, Integer>> arms = new ArrayList<>();
        private final List<Map<String, Integer>> legs = new ArrayList<>();

        Landmarks(Skeleton s) {
            this.s = s;
            int n = s.vertexCount();
            normal = new String[n];
            for (int v = 0; v < n; v++) {
                tokens.add(tokens(s.name(v)));
                normal[v] = String.join("", tokens.get(v));
            }
            for (int elbow : topmost("elbow")) {
                Map<String, Integer> arm = new LinkedHashMap<>();
                int upper = upperOf(elbow);
                arm.put("clavicle", clavicleAbove(upper));
                arm.put("upper-arm", upper);
                arm.put("elbow", elbow);
                arm.put("wrist", below(elbow, "wrist"));
                arms.add(arm);
            }
            for (int knee : topmost("knee")) {
                Map<String, Integer> leg = new LinkedHashMap<>();
                leg.put("hip", upperOf(knee));
                leg.put("knee", knee);
                leg.put("ankle", below(knee, "ankle"));
                legs.add(leg);
            }
            body.put("root", 0);
            body.put("chest", chest());
            List<Integer> heads = topmost("head");
            int head = -1;
            for (int h : heads) {
                if (head < 0 || (body.get("chest") >= 0 && isAncestor(body.get("chest"), h))) {
                    head = h;
                }
            }
            body.put("head", head);
        }

        /** The scopes (body, every arm, or every leg) in which both landmarks live. */
        List<Map<String, Integer>> scopes(String a, String b) {
            if (BODY.contains(a) && BODY.contains(b)) {
                return List.of(body);
            }
            if (ARM.contains(a) && ARM.contains(b)) {
                return arms;
            }
            if (LEG.contains(a) && LEG.contains(b)) {
                return legs;
            }
            throw new IllegalStateException("bone-groups.tsv: landmarks " + a + " and " + b
                    + " are not both of the body, an arm or a leg");
        }

        /** Bones from {@code top} (exclusive) down to {@code bottom} (inclusive); none unless top is above bottom. */
        void path(int top, int bottom, Set<Integer> out) {
            if (top < 0 || bottom < 0 || !isAncestor(top, bottom)) {
                return;
            }
            for (int v = bottom; v != top; v = s.parent(v)) {
                out.add(v);
            }
        }

        void subtree(int top, Set<Integer> out) {
            if (top < 0) {
                return;
            }
            for (int v = top + 1; v < s.vertexCount(); v++) {
                if (isAncestor(top, v)) {
                    out.add(v);
                }
            }
        }

        /** Whether {@code a} is a proper ancestor of {@code v}. */
        boolean isAncestor(int a, int v) {
            for (int p = s.parent(v); p >= 0; p = s.parent(p)) {
                if (p == a) {
                    return true;
                }
            }
            return false;
        }

        private boolean matches(String landmark, int v) {
            return !s.isEndSite(v) && s.parent(v) >= 0 && TABLE.patterns.get(landmark).matcher(normal[v]).matches();
        }

        private List<Integer> topmost(String landmark) {
            List<Integer> found = new ArrayList<>();
            for (int v = 0; v < s.vertexCount(); v++) {
                if (!matches(landmark, v)) {
                    continue;
                }
                boolean nested = false;
                for (int p = s.parent(v); p >= 0; p = s.parent(p)) {
                    nested |= matches(landmark, p);
                }
                if (!nested) {
                    found.add(v);
                }
            }
            return found;
        }

        private boolean isHelper(int v) {
            for (String t : tokens.get(v)) {
                if (TABLE.helper.contains(t)) {
                    return true;
                }
            }
            return false;
        }

        private String stem(int v) {
            StringBuilder b = new StringBuilder();
            for (String t : tokens.get(v)) {
                if (!TABLE.stemIgnore.contains(t)) {
                    b.append(t);
                }
            }
            return b.toString().replaceAll("[0-9]", "");
        }

        /** The joint that starts the segment ending at {@code middle}: its parent, past helpers and same-stem joints. */
        private int upperOf(int middle) {
            int u = s.parent(middle);
            while (u >= 0 && isHelper(u) && s.parent(u) >= 0) {
                u = s.parent(u);
            }
            while (u >= 0 && s.parent(u) >= 0 && s.childCount(s.parent(u)) == 1
                    && stem(s.parent(u)).equals(stem(u))) {
                u = s.parent(u);
            }
            return u;
        }

        /** The joint ending the segment that starts at {@code middle} (see the class comment). */
        private int below(int middle, String landmark) {
            int c = middle;
            for (int guard = 0; guard < s.vertexCount(); guard++) {
                int same = -1;
                int helper = -1;
                int best = -1;
                int end = -1;
                for (int k = 0; k < s.childCount(c); k++) {
                    int w = s.child(c, k);
                    if (s.isEndSite(w)) {
                        end = end < 0 ? w : end;
                    } else if (matches(landmark, w)) {
                        return w;
                    } else if (stem(w).equals(stem(middle))) {
                        same = w;
                    } else if (isHelper(w)) {
                        helper = largest(helper, w);
                    } else {
                        best = largest(best, w);
                    }
                }
                if (same >= 0) {
                    c = same;
                } else if (best >= 0) {
                    return best;
                } else if (helper >= 0) {
                    c = helper;
                } else {
                    return end;
                }
            }
            return -1;
        }

        private int largest(int a, int b) {
            return a < 0 || subtreeSize(b) > subtreeSize(a) ? b : a;
        }

        private int subtreeSize(int v) {
            int size = 1;
            for (int k = 0; k < s.childCount(v); k++) {
                size += subtreeSize(s.child(v, k));
            }
            return size;
        }

        /** The top of the chain of single-child joints above {@code upper}, or -1 if there is none. */
        private int clavicleAbove(int upper) {
            if (upper < 0) {
                return -1;
            }
            int c = upper;
            while (s.parent(c) >= 0 && s.parent(s.parent(c)) >= 0 && s.childCount(s.parent(c)) == 1) {
                c = s.parent(c);
            }
            return c == upper ? -1 : c;
        }

        private int chest() {
            List<Integer> tops = new ArrayList<>();
            for (Map<String, Integer> arm : arms) {
                int top = arm.get("clavicle") >= 0 ? arm.get("clavicle") : arm.get("upper-arm");
                if (top >= 0) {
                    tops.add(top);
                }
            }
            if (tops.isEmpty()) {
                return -1;
            }
            if (tops.size() == 1) {
                return s.parent(tops.get(0));
            }
            int lca = tops.get(0);
            for (int t : tops.subList(1, tops.size())) {
                lca = commonAncestor(lca, t);
            }
            return lca;
        }

        private int commonAncestor(int a, int b) {
            Set<Integer> above = new HashSet<>();
            for (int p = a; p >= 0; p = s.parent(p)) {
                above.add(p);
            }
            for (int p = b; p >= 0; p = s.parent(p)) {
                if (above.contains(p)) {
                    return p;
                }
            }
            return -1;
        }
    }

    /** The parsed {@code bone-groups.tsv}. */
    private static final class Table {
        final Set<String> drop = new HashSet<>();
        final Set<String> helper = new HashSet<>();
        final Set<String> stemIgnore = new HashSet<>();
        final Map<String, Pattern> patterns = new LinkedHashMap<>();
        final Map<String, String[]> groups = new LinkedHashMap<>();

        static Table load() {
            Table t = new Table();
            try (InputStream in = BoneGroups.class.getResourceAsStream("bone-groups.tsv")) {
                if (in == null) {
                    throw new IllegalStateException("bone-groups.tsv is missing from the class path");
                }
                BufferedReader r = new BufferedReader(new InputStreamReader(in, StandardCharsets.UTF_8));
                for (String line = r.readLine(); line != null; line = r.readLine()) {
                    if (line.isBlank() || line.startsWith("#")) {
                        continue;
                    }
                    String[] f = line.split("\t");
                    switch (f[0]) {
                        case "tokens" -> {
                            Set<String> target = switch (f[1]) {
                                case "drop" -> t.drop;
                                case "helper" -> t.helper;
                                case "stem-ignore" -> t.stemIgnore;
                                default -> throw new IllegalStateException("bone-groups.tsv: tokens " + f[1]);
                            };
                            target.addAll(Arrays.asList(f[2].trim().split(" +")));
                        }
                        case "pattern" -> t.patterns.put(f[1], Pattern.compile(f[2]));
                        case "group" -> t.groups.put(f[1], Arrays.copyOfRange(f, 2, f.length));
                        default -> throw new IllegalStateException("bone-groups.tsv: unknown line " + line);
                    }
                }
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
            return t;
        }
    }
}
