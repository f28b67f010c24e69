package org.retarget.skeleton;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Which vertex (joint or End Site) of a source skeleton each vertex of a target skeleton stands for:
 * at most one source vertex per target vertex and the other way round, and <em>tree-consistent</em>:
 * the nearest mapped ancestor of a mapped target vertex corresponds to the nearest mapped ancestor of
 * its source vertex. The mapped pairs are the vertices of the dynDGP across two rigs.
 *
 * <p>{@link #automatic} decides, in this order (each target vertex's reason says which):
 * <ol>
 * <li>the same tree (names and parents): every vertex is itself ({@link #identity});</li>
 * <li>the {@link BodyMap} landmarks both rigs have: pelvis, chest, head, head top, and per side
 *     clavicle, upper arm, forearm, hand, fingertip, thigh, shin, foot, toe, toe tip — where one
 *     rig's fingertip (toe tip) reaches over 1.3 × as far from the hand (foot), relative to the
 *     forearm (shin), as the other's, its tip is the vertex on the way there at the other's reach;</li>
 * <li>the joints strictly between two consecutive landmarks (spine between pelvis and chest, neck
 *     between chest and head, twist or hip joints inside a limb, …), matched along the chain by arc
 *     length: each chain's joints sit at fractions τ(top, v) / τ(top, bottom), and an
 *     order-preserving one-to-one matching minimises Σ |f − g| with a cost of {@value #SKIP_COST}
 *     for each joint left out, so chains of different lengths pair the joints that sit at about the
 *     same place and leave the others unmapped;</li>
 * <li>fingers below the hands by finger word and number ({@code LeftHandIndex1}, {@code index_01_l},
 *     {@code Index1_L} are all index 1; {@code LeftInHandIndex} index 0);</li>
 * <li>any other joint whose normalised name and side equal a source joint's under the same mapped
 *     parent; and an End Site that is the only End Site child of a mapped joint on both sides (and
 *     not at its joint: LaFAN1's End Sites have offset 0).</li>
 * </ol>
 * Immutable.
 */
public final class Correspondence {
    /** The arc-length matching's cost of leaving a chain joint unmapped. */
    public static final double SKIP_COST = 0.15;

    /** The landmarks a retarget cannot do without (when the target has them). */
    public static final List<String> CORE = List.of("pelvis", "head",
            "left-clavicle", "left-upper-arm", "left-forearm", "left-hand",
            "right-clavicle", "right-upper-arm", "right-forearm", "right-hand",
            "left-thigh", "left-shin", "left-foot", "right-thigh", "right-shin", "right-foot");

    private static final Pattern FINGER = Pattern.compile("(thumb|index|middle|mid|ring|pinky|little)[a-z]*?([0-9]*)");

    private final Skeleton source;
    private final Skeleton target;
    /** Per target vertex: its source vertex or −1. */
    private final int[] sourceOf;
    private final String[] reason;
    /** Per source vertex: its target vertex or −1; the pairs in ascending source order. */
    private final int[] targetOf;
    private final int[] pairSources;
    private final int[] pairTargets;

    private Correspondence(Skeleton source, Skeleton target, int[] sourceOf, String[] reason) {
        this.source = source;
        this.target = target;
        this.sourceOf = sourceOf;
        this.reason = reason;
        this.targetOf = new int[source.vertexCount()];
        Arrays.fill(targetOf, -1);
        int m = 0;
        for (int v = 0; v < sourceOf.length; v++) {
            if (sourceOf[v] >= 0) {
                targetOf[sourceOf[v]] = v;
                m++;
            }
        }
        this.pairSources = new int[m];
        this.pairTargets = new int[m];
        int k = 0;
        for (int u = 0; u < targetOf.length; u++) {
            if (targetOf[u] >= 0) {
                pairSources[k] = u;
                pairTargets[k] = targetOf[u];
                k++;
            }
        }
    }

    /** Every vertex of {@code skeleton} to itself. */
    public static Correspondence identity(Skeleton skeleton) {
        return sameTreePairs(skeleton, skeleton);
    }

    /** Every vertex of {@code target} to the source vertex of the same index (same tree). */
    private static Correspondence sameTreePairs(Skeleton source, Skeleton target) {
        int n = source.vertexCount();
        int[] map = new int[n];
        String[] why = new String[n];
        for (int v = 0; v < n; v++) {
            map[v] = v;
            why[v] = "same tree";
        }
        return new Correspondence(source, target, map, why);
    }

    /** Whether the two skeletons have the same tree: names, parents and End Sites. */
    public static boolean sameTree(Skeleton a, Skeleton b) {
        if (a.vertexCount() != b.vertexCount()) {
            return false;
        }
        for (int v = 0; v < a.vertexCount(); v++) {
            if (!a.name(v).equals(b.name(v)) || a.parent(v) != b.parent(v) || a.isEndSite(v) != b.isEndSite(v)) {
                return false;
            }
        }
        return true;
    }

    /** The correspondence found from names and trees (see the class comment). */
    public static Correspondence automatic(Skeleton source, Skeleton target) {
        if (sameTree(source, target)) {
            return sameTreePairs(source, target);
        }
        return new Builder(source, target).build();
    }

    /**
     * Reads a map file's text: lines {@code TARGET<TAB>SOURCE} ({@code -} for unmapped), {@code #}
     * comment lines, text after a tab and {@code #}, trailing tabs, a byte order mark and blank
     * lines ignored; target vertices not listed are unmapped. Fails with
     * {@code FILE:LINE: expected …} for a malformed line, an unknown joint, a duplicate or a pair
     * that breaks the tree order.
     */
    public static Correspondence parse(String text, String fileName, Skeleton source, Skeleton target) {
        int[] map = new int[target.vertexCount()];
        Arrays.fill(map, -1);
        String[] why = new String[target.vertexCount()];
        Arrays.fill(why, "not in " + fileName);
        int[] targetLine = new int[target.vertexCount()];
        Map<Integer, Integer> sourceLine = new HashMap<>();
        String[] lines = (text.startsWith("\uFEFF") ? text.substring(1) : text).split("\r?\n|\r", -1);
        for (int i = 0; i < lines.length; i++) {
            String line = lines[i];
            int number = i + 1;
            if (line.isBlank() || line.stripLeading().startsWith("#")) {
                continue;
            }
            int comment = line.indexOf("\t#");
            String content = comment >= 0 ? line.substring(0, comment) : line;
            String[] f = content.replaceAll("\t+\\s*$", "").split("\t", -1);
            if (f.length != 2 || f[0].isBlank() || f[1].isBlank()) {
                throw new MapFormatException(fileName + ":" + number
                        + ": expected TARGET<TAB>SOURCE (a joint of the character, a tab, a joint of the clip or -), found \""
                        + line + "\"");
            }
            String t = f[0].strip();
            String s = f[1].strip();
            if (!target.contains(t)) {
                throw new MapFormatException(fileName + ":" + number + ": expected a joint of the character, found \""
                        + t + "\" (joints: " + abbreviated(target) + ")");
            }
            int tv = target.indexOf(t);
            if (targetLine[tv] > 0) {
                throw new MapFormatException(fileName + ":" + number + ": expected each character joint once, found \""
                        + t + "\" again (first on line " + targetLine[tv] + ")");
            }
            targetLine[tv] = number;
            why[tv] = "line " + number + " of " + fileName;
            if (s.equals("-")) {
                continue;
            }
            if (!source.contains(s)) {
                throw new MapFormatException(fileName + ":" + number + ": expected a joint of the clip or -, found \""
                        + s + "\" (joints: " + abbreviated(source) + ")");
            }
            int sv = source.indexOf(s);
            Integer before = sourceLine.put(sv, number);
            if (before != null) {
                throw new MapFormatException(fileName + ":" + number + ": expected each clip joint once, found \""
                        + s + "\" again (first on line " + before + ")");
            }
            map[tv] = sv;
        }
        Correspondence c = new Correspondence(source, target, map, why);
        String broken = c.treeInconsistency();
        if (broken != null) {
            int tv = target.indexOf(broken.substring(0, broken.indexOf('\u0000')));
            throw new MapFormatException(fileName + ":" + targetLine[tv] + ": expected the tree's order, found "
                    + broken.substring(broken.indexOf('\u0000') + 1));
        }
        return c;
    }

    private static String abbreviated(Skeleton s) {
        List<String> names = s.jointNames();
        return names.size() <= 12 ? String.join(", ", names)
                : String.join(", ", names.subList(0, 12)) + ", … (" + names.size() + " in all; 'retarget inspect' lists them)";
    }

    /**
     * The map file text: a header, then per target vertex a {@code #} line saying how it was decided
     * and the line {@code TARGET<TAB>SOURCE} ({@code -} where unmapped). {@code howToUse}, when not
     * empty, ends the header's second line (how the caller takes the file back).
     */
    public String format(String sourceName, String targetName, String howToUse) {
        StringBuilder b = new StringBuilder();
        b.append("# retarget map: joints of the character ").append(targetName).append(" <TAB> joints of the clip ")
                .append(sourceName).append('\n');
        b.append("# ").append(mappedCount()).append(" of ").append(target.vertexCount())
                .append(" character vertices mapped; '-' = unmapped (kept at its rest pose relative to its parent)")
                .append(howToUse.isEmpty() ? "" : "; " + howToUse).append('\n');
        for (int v = 0; v < target.vertexCount(); v++) {
            b.append("# ").append(reason[v]).append('\n');
            b.append(target.name(v)).append('\t').append(sourceOf[v] < 0 ? "-" : source.name(sourceOf[v])).append('\n');
        }
        return b.toString();
    }

    public Skeleton source() {
        return source;
    }

    /** The same pairs onto {@code sameTree}, a skeleton with the target's tree (other offsets). */
    public Correspondence withTarget(Skeleton sameTree) {
        if (!sameTree(sameTree, target)) {
            throw new IllegalArgumentException("withTarget needs the target's tree");
        }
        return new Correspondence(source, sameTree, sourceOf, reason);
    }

    public Skeleton target() {
        return target;
    }

    /** The source vertex of target vertex {@code v}, or −1. */
    public int sourceOf(int v) {
        return sourceOf[v];
    }

    /** How the pair of target vertex {@code v} was decided (or why it is unmapped). */
    public String reason(int v) {
        return reason[v];
    }

    /** The target vertex of source vertex {@code u}, or −1. */
    public int targetOf(int u) {
        return targetOf[u];
    }

    public int mappedCount() {
        return pairSources.length;
    }

    /**
     * How much bigger the target is: Σ τ̂ / Σ τ over the reduced tree's edges (the tree paths from each
     * mapped vertex to its nearest mapped ancestor), a size ratio that does not depend on the rest
     * poses; exactly 1 for the identity.
     */
    public double sizeRatio() {
        if (isIdentity()) {
            return 1.0;
        }
        double here = 0;
        double there = 0;
        for (int v = 0; v < sourceOf.length; v++) {
            if (sourceOf[v] < 0) {
                continue;
            }
            int p = mappedAncestor(target, v, sourceOf);
            if (p < 0) {
                continue;
            }
            double a = target.pathLengthDown(p, v);
            double b = source.pathLengthDown(sourceOf[p], sourceOf[v]);
            if (a >= 0 && b >= 0) {
                here += a;
                there += b;
            }
        }
        return there > 0 ? here / there : 1.0;
    }

    /**
     * Whether source and target are the same tree with the same channel layout and every vertex
     * mapped to itself (a rig with the clip's names but other channel orders is another rig).
     */
    public boolean isIdentity() {
        if (!source.sameTopology(target)) {
            return false;
        }
        for (int v = 0; v < sourceOf.length; v++) {
            if (sourceOf[v] != v) {
                return false;
            }
        }
        return true;
    }

    /** The mapped pairs' source vertices, in ascending source order; {@link #pairTargets()} matches it. */
    public int[] pairSources() {
        return pairSources.clone();
    }

    /** The mapped pairs' target vertices, in the order of {@link #pairSources()}. */
    public int[] pairTargets() {
        return pairTargets.clone();
    }

    /**
     * The core landmarks ({@link #CORE}) the target has but no source vertex stands for, as
     * {@code landmark Name}; empty when the correspondence can drive a retarget.
     */
    public List<String> unmappedCore() {
        Map<String, Integer> lm = BodyMap.of(target).landmarks();
        List<String> missing = new ArrayList<>();
        for (String name : CORE) {
            int v = lm.get(name);
            if (v >= 0 && sourceOf[v] < 0) {
                missing.add(name + " " + target.name(v));
            }
        }
        return missing;
    }

    /**
     * The first vertex that breaks the tree order, as {@code NAME\0explanation}, or null: a mapped
     * target vertex whose nearest mapped ancestor does not correspond to its source's nearest mapped
     * ancestor.
     */
    private String treeInconsistency() {
        boolean[] sourceMapped = new boolean[source.vertexCount()];
        for (int s : sourceOf) {
            if (s >= 0) {
                sourceMapped[s] = true;
            }
        }
        for (int v = 0; v < target.vertexCount(); v++) {
            if (sourceOf[v] < 0) {
                continue;
            }
            int tAncestor = mappedAncestor(target, v, sourceOf);
            int sAncestor = mappedAncestorSource(sourceOf[v], sourceMapped);
            int expected = tAncestor < 0 ? -1 : sourceOf[tAncestor];
            if (expected != sAncestor) {
                return target.name(v) + '\u0000' + target.name(v) + " → " + source.name(sourceOf[v])
                        + ", whose nearest mapped ancestor is " + (tAncestor < 0 ? "none" : target.name(tAncestor))
                        + " in the character but " + (sAncestor < 0 ? "none" : source.name(sAncestor))
                        + " in the clip (map ancestors to ancestors)";
            }
        }
        return null;
    }

    private static int mappedAncestor(Skeleton s, int v, int[] map) {
        for (int p = s.parent(v); p >= 0; p = s.parent(p)) {
            if (map[p] >= 0) {
                return p;
            }
        }
        return -1;
    }

    private int mappedAncestorSource(int u, boolean[] mapped) {
        for (int p = source.parent(u); p >= 0; p = source.parent(p)) {
            if (mapped[p]) {
                return p;
            }
        }
        return -1;
    }

    /** The automatic correspondence between two different trees. */
    private static final class Builder {
        private final Skeleton source;
        private final Skeleton target;
        private final BodyMap sourceMap;
        private final BodyMap targetMap;
        private final int[] map;
        private final String[] why;
        private final boolean[] used;
        private final double[] sourceRootDistance;
        private final double[] targetRootDistance;
        /** Per vertex: a bit per landmark at or below it (which landmarks its subtree holds). */
        private final long[] sourceBelow;
        private final long[] targetBelow;

        Builder(Skeleton source, Skeleton target) {
            this.source = source;
            this.target = target;
            this.sourceMap = BodyMap.of(source);
            this.targetMap = BodyMap.of(target);
            this.map = new int[target.vertexCount()];
            this.why = new String[target.vertexCount()];
            this.used = new boolean[source.vertexCount()];
            Arrays.fill(map, -1);
            Arrays.fill(why, "unmapped: no joint of the clip found for it");
            this.sourceRootDistance = rootDistances(source);
            this.targetRootDistance = rootDistances(target);
            this.sourceBelow = landmarksBelow(source, sourceMap, targetMap);
            this.targetBelow = landmarksBelow(target, targetMap, sourceMap);
        }

        /** Per vertex of {@code s}: a bit per landmark (of those both rigs have) at or below it. */
        private static long[] landmarksBelow(Skeleton s, BodyMap map, BodyMap other) {
            long[] below = new long[s.vertexCount()];
            int bit = 0;
            Map<String, Integer> there = other.landmarks();
            for (Map.Entry<String, Integer> e : map.landmarks().entrySet()) {
                if (there.get(e.getKey()) >= 0) {
                    for (int w = e.getValue(); w >= 0; w = s.parent(w)) {
                        below[w] |= 1L << bit;
                    }
                }
                bit++;
            }
            return below;
        }

        Correspondence build() {
            Map<String, Integer> s = new LinkedHashMap<>(sourceMap.landmarks());
            Map<String, Integer> t = new LinkedHashMap<>(targetMap.landmarks());
            Map<String, String> tipReason = new HashMap<>();
            for (BodyMap.Side side : BodyMap.Side.values()) {
                String p = side.word() + "-";
                matchTips(s, t, p + "forearm", p + "hand", p + "hand-tip", tipReason);
                matchTips(s, t, p + "shin", p + "foot", p + "toe-tip", tipReason);
            }
            for (Map.Entry<String, Integer> e : t.entrySet()) {
                int sv = s.get(e.getKey());
                if (e.getValue() >= 0 && sv >= 0) {
                    pair(e.getValue(), sv, tipReason.getOrDefault(e.getKey(), "landmark " + e.getKey()));
                }
            }
            for (String[] chain : chains(s, t)) {
                matchChain(s.get(chain[0]), s.get(chain[1]), t.get(chain[0]), t.get(chain[1]),
                        chain[0] + " → " + chain[1]);
            }
            for (BodyMap.Side side : BodyMap.Side.values()) {
                int sh = s.get(side.word() + "-hand");
                int th = t.get(side.word() + "-hand");
                if (sh >= 0 && th >= 0) {
                    matchFingers(sh, th, side.word());
                }
            }
            for (int v = 0; v < target.vertexCount(); v++) {
                if (map[v] < 0 && !target.isEndSite(v)) {
                    matchByName(v);
                }
            }
            for (int v = 0; v < target.vertexCount(); v++) {
                if (map[v] < 0 && target.isEndSite(v)) {
                    matchEndSite(v);
                }
            }
            dropInconsistent();
            return new Correspondence(source, target, map, why);
        }

        /** How much longer one rig's tip may reach, relative to its limb, before the tips do not pair. */
        private static final double TIP_REACH = 1.3;

        /**
         * Where one rig's tip reaches much farther from its base landmark ({@code base}, the hand or
         * foot) than the other's, relative to the limb segment above ({@code limb} → base) — CMU's
         * hand "tip" is a knuckle-length stub, 0.33–0.37 forearms from the wrist, a Rokoko or CC
         * fingertip 0.6–0.8 —, the longer rig's tip landmark becomes the vertex on its way to the tip
         * at the shorter one's reach.
         */
        private void matchTips(Map<String, Integer> s, Map<String, Integer> t, String limb, String base, String tip,
                Map<String, String> reasons) {
            if (s.get(limb) < 0 || s.get(base) < 0 || s.get(tip) < 0 || t.get(limb) < 0 || t.get(base) < 0
                    || t.get(tip) < 0) {
                return;
            }
            double reachS = reach(source, s.get(limb), s.get(base), s.get(tip));
            double reachT = reach(target, t.get(limb), t.get(base), t.get(tip));
            if (reachT > TIP_REACH * reachS) {
                int v = atReach(target, t.get(limb), t.get(base), t.get(tip), reachS);
                reasons.put(tip, String.format(Locale.ROOT, "%s at the clip's reach (%.2f of the limb above; this"
                        + " rig's tip reaches %.2f)", tip, reachS, reachT));
                t.put(tip, v);
            } else if (reachS > TIP_REACH * reachT) {
                s.put(tip, atReach(source, s.get(limb), s.get(base), s.get(tip), reachT));
                reasons.put(tip, String.format(Locale.ROOT, "%s at this rig's reach (%.2f of the limb above; the"
                        + " clip's tip reaches %.2f)", tip, reachT, reachS));
            }
        }

        private static double reach(Skeleton sk, int limb, int base, int tip) {
            double[] x = sk.restPositions();
            double segment = ForwardKinematics.distance(x, limb, base);
            return segment > 0 ? ForwardKinematics.distance(x, base, tip) / segment : 0;
        }

        /** The vertex on the path base → tip (the tip included) whose reach is nearest {@code wanted}. */
        private static int atReach(Skeleton sk, int limb, int base, int tip, double wanted) {
            int best = tip;
            double bestGap = Double.POSITIVE_INFINITY;
            for (int v = tip; v != base && v >= 0; v = sk.parent(v)) {
                double gap = Math.abs(reach(sk, limb, base, v) - wanted);
                if (gap < bestGap) {
                    bestGap = gap;
                    best = v;
                }
            }
            return best;
        }


        private void pair(int tv, int sv, String reason) {
            if (map[tv] >= 0 || used[sv]) {
                return;
            }
            map[tv] = sv;
            used[sv] = true;
            why[tv] = reason + ": " + source.name(sv);
        }

        /** The chains between consecutive landmarks whose ends both rigs have. */
        private static List<String[]> chains(Map<String, Integer> s, Map<String, Integer> t) {
            List<String[]> chains = new ArrayList<>();
            List<List<String>> sequences = new ArrayList<>();
            sequences.add(List.of("pelvis", "chest", "head", "head-top"));
            for (BodyMap.Side side : BodyMap.Side.values()) {
                String p = side.word() + "-";
                sequences.add(List.of("chest", p + "clavicle", p + "upper-arm", p + "forearm", p + "hand",
                        p + "hand-tip"));
                sequences.add(List.of("pelvis", p + "thigh", p + "shin", p + "foot", p + "toe", p + "toe-tip"));
            }
            for (List<String> seq : sequences) {
                String last = null;
                for (String name : seq) {
                    if (s.get(name) >= 0 && t.get(name) >= 0) {
                        if (last != null) {
                            chains.add(new String[] {last, name});
                        }
                        last = name;
                    }
                }
            }
            return chains;
        }

        private void matchChain(int sTop, int sBottom, int tTop, int tBottom, String chain) {
            List<Integer> a = sourceMap.between(sTop, sBottom);
            List<Integer> b = targetMap.between(tTop, tBottom);
            if (a.isEmpty() || b.isEmpty()) {
                return;
            }
            double[] f = fractions(a, sTop, sBottom, sourceRootDistance);
            double[] g = fractions(b, tTop, tBottom, targetRootDistance);
            int n = a.size();
            int m = b.size();
            double[][] cost = new double[n + 1][m + 1];
            for (int i = 0; i <= n; i++) {
                for (int j = 0; j <= m; j++) {
                    if (i == 0 || j == 0) {
                        cost[i][j] = (i + j) * SKIP_COST;
                        continue;
                    }
                    double pairCost = cost[i - 1][j - 1] + pairCost(a.get(i - 1), b.get(j - 1), f[i - 1], g[j - 1]);
                    cost[i][j] = Math.min(pairCost, Math.min(cost[i - 1][j], cost[i][j - 1]) + SKIP_COST);
                }
            }
            for (int i = n, j = m; i > 0 && j > 0;) {
                double pairCost = cost[i - 1][j - 1] + pairCost(a.get(i - 1), b.get(j - 1), f[i - 1], g[j - 1]);
                if (cost[i][j] == pairCost) {
                    pair(b.get(j - 1), a.get(i - 1), String.format(Locale.ROOT,
                            "chain %s by arc length (%.2f here, %.2f in the clip)", chain, g[j - 1], f[i - 1]));
                    i--;
                    j--;
                } else if (cost[i][j] == cost[i - 1][j] + SKIP_COST) {
                    i--;
                } else {
                    j--;
                }
            }
            for (int v : b) {
                if (map[v] < 0) {
                    why[v] = String.format(Locale.ROOT, "unmapped: chain %s has no clip joint near this one's"
                            + " arc length %.2f", chain, g[b.indexOf(v)]);
                }
            }
        }

        /**
         * |f − g|, or infinite when the two joints hold other landmarks below them (a joint shared
         * by both legs never pairs with one leg's hip joint).
         */
        private double pairCost(int sourceVertex, int targetVertex, double f, double g) {
            return sourceBelow[sourceVertex] == targetBelow[targetVertex] ? Math.abs(f - g) : Double.POSITIVE_INFINITY;
        }

        private static double[] fractions(List<Integer> chain, int top, int bottom, double[] rootDistance) {
            double total = rootDistance[bottom] - rootDistance[top];
            double[] f = new double[chain.size()];
            for (int i = 0; i < f.length; i++) {
                f[i] = total > 0 ? (rootDistance[chain.get(i)] - rootDistance[top]) / total : (i + 1.0) / (f.length + 1);
            }
            return f;
        }

        private static double[] rootDistances(Skeleton s) {
            double[] d = new double[s.vertexCount()];
            for (int v = 0; v < d.length; v++) {
                d[v] = s.parent(v) < 0 ? 0 : d[s.parent(v)] + s.boneLength(v);
            }
            return d;
        }

        private void matchFingers(int sourceHand, int targetHand, String side) {
            Map<String, Integer> sourceKeys = fingerKeys(source, sourceMap, sourceHand);
            Map<String, Integer> targetKeys = fingerKeys(target, targetMap, targetHand);
            for (Map.Entry<String, Integer> e : targetKeys.entrySet()) {
                Integer sv = sourceKeys.get(e.getKey());
                if (sv != null && sv >= 0 && e.getValue() >= 0) {
                    pair(e.getValue(), sv, side + " finger " + e.getKey());
                }
            }
        }

        /** Finger joints below {@code hand} by key (word + number), −1 for keys that occur twice. */
        private static Map<String, Integer> fingerKeys(Skeleton s, BodyMap bm, int hand) {
            Map<String, Integer> keys = new LinkedHashMap<>();
            for (int v = hand + 1; v < s.vertexCount(); v++) {
                if (s.isEndSite(v) || !bm.isAncestor(hand, v) || bm.isHelper(v)) {
                    continue;
                }
                Matcher m = FINGER.matcher(bm.normalisedName(v));
                if (m.find()) {
                    String word = m.group(1).equals("mid") ? "middle" : m.group(1).equals("little") ? "pinky" : m.group(1);
                    String number = m.group(2).isEmpty() ? "0" : m.group(2);
                    String key = word + " " + number;
                    keys.put(key, keys.containsKey(key) ? -1 : v);
                }
            }
            return keys;
        }

        private void matchByName(int tv) {
            int tParent = mappedAncestor(target, tv, map);
            if (tParent < 0) {
                return;
            }
            String name = targetMap.normalisedName(tv);
            int side = BodyMap.sideOfName(target.name(tv));
            int found = -1;
            for (int sv = 0; sv < source.vertexCount(); sv++) {
                if (used[sv] || source.isEndSite(sv) || !sourceMap.normalisedName(sv).equals(name)
                        || BodyMap.sideOfName(source.name(sv)) != side || name.isEmpty()) {
                    continue;
                }
                if (nearestUsedAncestor(sv) == map[tParent]) {
                    if (found >= 0) {
                        return; // ambiguous
                    }
                    found = sv;
                }
            }
            if (found >= 0) {
                pair(tv, found, "same normalised name \"" + name + "\" under " + target.name(tParent));
            }
        }

        private int nearestUsedAncestor(int sv) {
            for (int p = source.parent(sv); p >= 0; p = source.parent(p)) {
                if (used[p]) {
                    return p;
                }
            }
            return -1;
        }

        private void matchEndSite(int tv) {
            int tp = target.parent(tv);
            int sp = map[tp];
            if (sp < 0) {
                return;
            }
            int te = onlyEndSiteChild(target, tp);
            int se = onlyEndSiteChild(source, sp);
            // an End Site at its joint (offset 0, as in LaFAN1) is no point of its own to pair
            if (te == tv && se >= 0 && target.boneLength(te) > BodyMap.TIP_MIN * target.height()
                    && source.boneLength(se) > BodyMap.TIP_MIN * source.height()) {
                pair(tv, se, "the End Site of " + target.name(tp));
            }
        }

        private static int onlyEndSiteChild(Skeleton s, int v) {
            int found = -1;
            for (int k = 0; k < s.childCount(v); k++) {
                int c = s.child(v, k);
                if (s.isEndSite(c)) {
                    if (found >= 0) {
                        return -1;
                    }
                    found = c;
                }
            }
            return found;
        }

        /** Unmaps (in target order, parents first) every pair whose mapped ancestors disagree. */
        private void dropInconsistent() {
            for (int v = 0; v < target.vertexCount(); v++) {
                if (map[v] < 0) {
                    continue;
                }
                int ta = mappedAncestor(target, v, map);
                int expected = ta < 0 ? -1 : map[ta];
                int sa = -1;
                for (int p = source.parent(map[v]); p >= 0; p = source.parent(p)) {
                    if (used[p]) {
                        sa = p;
                        break;
                    }
                }
                if (expected != sa) {
                    used[map[v]] = false;
                    why[v] = "unmapped: " + why[v] + " would break the tree order (its nearest mapped ancestor is "
                            + (ta < 0 ? "none" : target.name(ta)) + " here, " + (sa < 0 ? "none" : source.name(sa))
                            + " in the clip)";
                    map[v] = -1;
                }
            }
        }
    }
}
