package org.retarget.skeleton;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;

/**
 * The humanoid landmarks of one skeleton, whatever its joints are called: the pelvis, the spine and
 * neck chains, the chest, the head and its top, and per side the clavicle, upper arm, forearm, hand
 * and fingertip, the thigh, shin, foot, toe and toe tip. A landmark is the vertex where its bone
 * <em>starts</em> (the forearm is the joint at the elbow), End Sites for the tips.
 *
 * <p>Names decide only what they can; the tree decides the rest (vocabulary in {@code body-parts.tsv}):
 * <ul>
 * <li>each limb is found from its middle joint, the topmost joint whose normalised name matches the
 *     elbow or knee pattern ({@code LeftForeArm}, {@code lowerarm_l}, {@code CC_Base_L_Calf},
 *     {@code LeftElbow}, {@code l_low_leg}, …);</li>
 * <li>upper arm / thigh = the middle joint's parent, walking up past twist/roll helpers and joints of
 *     the same stem on the bone's line ({@code upperleg01 → upperleg02}); so in 3ds Max/Biped-style
 *     {@code LeftCollar → LeftShoulder → LeftElbow} the "shoulder" is the upper arm, in CMU's
 *     {@code LeftShoulder → LeftArm → LeftForeArm} the clavicle;</li>
 * <li>hand / foot = below the middle joint, the child matching the wrist/ankle pattern, else through
 *     same-stem and helper joints to the first other joint (or End Site);</li>
 * <li>clavicle = the top of the chain of single-child joints above the upper arm (none when the arm
 *     leaves the torso directly);</li>
 * <li>chest = the lowest common ancestor of the arms' tops; head = the topmost joint matching the
 *     head pattern (below the chest when there are several); pelvis = the lowest common ancestor of
 *     the thighs and the chest, so that a floor-level root above the hips is not the pelvis;</li>
 * <li>spine = the joints strictly between pelvis and chest, neck = strictly between chest and head;</li>
 * <li>tips: hand and toe tip = the End Site farthest (in posture 0) from the hand or foot in its
 *     subtree; head top = the head's End Site, or the end of a {@code HeadTop}-like chain (none
 *     on heads with only face joints); tips closer than 0.1 % of the height to their landmark are
 *     none (LaFAN1's End Sites have offset 0); toe = the first joint below the foot on the way to
 *     the toe tip;</li>
 * <li>side: from the left/right tokens of the limb's joint names ({@code Left}, {@code l_},
 *     {@code _R}, {@code lShldr}, {@code CC_Base_L_}), else from posture 0: left is +x (CMU and most
 *     BVH files face +z with y up).</li>
 * </ul>
 * Immutable. Missing landmarks are −1.
 */
public final class BodyMap {
    private static final BodyVocabulary TABLE = BodyVocabulary.TABLE;
    /** A tip (End Site) must be this fraction of the height away from its landmark. */
    static final double TIP_MIN = 1e-3;

    /** A side of the body. */
    public enum Side {
        LEFT, RIGHT;

        /** {@code left} or {@code right}. */
        public String word() {
            return this == LEFT ? "left" : "right";
        }
    }

    /** One arm's landmarks (vertices, −1 where absent). */
    public record Arm(Side side, int clavicle, int upperArm, int forearm, int hand, int handTip) {
    }

    /** One leg's landmarks (vertices, −1 where absent). */
    public record Leg(Side side, int thigh, int shin, int foot, int toe, int toeTip) {
    }

    private final Skeleton s;
    private final String[] normal;
    private final List<List<String>> tokens = new ArrayList<>();
    /** Per landmark, which vertices are named like it ({@link #verticesNamedLike}). */
    private final Map<String, boolean[]> named = new HashMap<>();
    /** BoneGroups' landmarks: root, chest, head; clavicle, upper-arm, elbow, wrist; hip, knee, ankle. */
    final Map<String, Integer> bodyLandmarks = new LinkedHashMap<>();
    final List<Map<String, Integer>> armLandmarks = new ArrayList<>();
    final List<Map<String, Integer>> legLandmarks = new ArrayList<>();
    private final List<Arm> arms = new ArrayList<>();
    private final List<Leg> legs = new ArrayList<>();
    private final int pelvis;
    private final int chest;
    private final int head;
    private final int headTop;
    private final double[] rest;

    private BodyMap(Skeleton s) {
        this.s = s;
        int n = s.vertexCount();
        this.rest = s.restPositions();
        normal = new String[n];
        for (int v = 0; v < n; v++) {
            tokens.add(TABLE.tokens(s.name(v)));
            normal[v] = String.join("", tokens.get(v));
        }
        for (int elbow : topmost("elbow")) {
            Map<String, Integer> arm = new LinkedHashMap<>();
            int upper = upperOf(elbow);
            arm.put("clavicle", clavicleAbove(upper));
            arm.put("upper-arm", upper);
            arm.put("elbow", elbow);
            arm.put("wrist", below(elbow, "wrist"));
            armLandmarks.add(arm);
        }
        for (int knee : topmost("knee")) {
            Map<String, Integer> leg = new LinkedHashMap<>();
            leg.put("hip", upperOf(knee));
            leg.put("knee", knee);
            leg.put("ankle", below(knee, "ankle"));
            legLandmarks.add(leg);
        }
        bodyLandmarks.put("root", 0);
        this.chest = chestOf();
        bodyLandmarks.put("chest", chest);
        int h = -1;
        for (int candidate : topmost("head")) {
            if (h < 0 || (chest >= 0 && isAncestor(chest, candidate))) {
                h = candidate;
            }
        }
        this.head = h;
        bodyLandmarks.put("head", head);
        this.headTop = headTopOf();
        this.pelvis = pelvisOf();
        Side[] armSides = sides(armLandmarks, "elbow");
        for (int i = 0; i < armLandmarks.size(); i++) {
            Map<String, Integer> a = armLandmarks.get(i);
            int wrist = a.get("wrist");
            boolean wristIsJoint = wrist >= 0 && !s.isEndSite(wrist);
            arms.add(new Arm(armSides[i], a.get("clavicle"), a.get("upper-arm"), a.get("elbow"),
                    wristIsJoint ? wrist : -1, wristIsJoint ? farthestEndSite(wrist) : wrist));
        }
        Side[] legSides = sides(legLandmarks, "knee");
        for (int i = 0; i < legLandmarks.size(); i++) {
            Map<String, Integer> l = legLandmarks.get(i);
            int ankle = l.get("ankle");
            boolean ankleIsJoint = ankle >= 0 && !s.isEndSite(ankle);
            int tip = ankleIsJoint ? farthestEndSite(ankle) : ankle;
            legs.add(new Leg(legSides[i], l.get("hip"), l.get("knee"), ankleIsJoint ? ankle : -1,
                    ankleIsJoint ? toeOf(ankle, tip) : -1, tip));
        }
    }

    /** The landmarks of {@code skeleton} (made once per skeleton: the stages of a run all ask). */
    public static BodyMap of(Skeleton skeleton) {
        BodyMap map = skeleton.bodyMap;
        if (map == null) {
            map = new BodyMap(skeleton);
            skeleton.bodyMap = map;
        }
        return map;
    }

    public Skeleton skeleton() {
        return s;
    }

    /** The joint that moves legs and spine together (−1 if not found). */
    public int pelvis() {
        return pelvis;
    }

    /** Where the arms (clavicles) branch off the spine (−1 if not found). */
    public int chest() {
        return chest;
    }

    public int head() {
        return head;
    }

    /** The End Site on top of the head (−1 if none). */
    public int headTop() {
        return headTop;
    }

    /** The joints strictly between pelvis and chest, from the pelvis up. */
    public List<Integer> spine() {
        return between(pelvis, chest);
    }

    /** The joints strictly between chest and head, from the chest up. */
    public List<Integer> neck() {
        return between(chest, head);
    }

    /** Every arm found (normally two). */
    public List<Arm> arms() {
        return List.copyOf(arms);
    }

    /**
     * The pairs whose distance shows where the hands touch, as a viewer sees it: the two hands (wrist
     * joints, when there are two arms with a wrist joint each), and each arm's fingertip (else its
     * wrist) with the head top (else the head joint); absent landmarks give no pair.
     */
    public int[][] handContactPairs() {
        List<int[]> pairs = new ArrayList<>();
        if (arms.size() == 2 && arms.get(0).hand() >= 0 && arms.get(1).hand() >= 0) {
            pairs.add(new int[] {arms.get(0).hand(), arms.get(1).hand()});
        }
        for (Arm arm : arms) {
            boolean tips = headTop >= 0 && arm.handTip() >= 0;
            int h = tips ? headTop : head;
            int a = tips ? arm.handTip() : arm.hand();
            if (h >= 0 && a >= 0) {
                pairs.add(new int[] {a, h});
            }
        }
        return pairs.toArray(new int[0][]);
    }

    /** Every leg found (normally two). */
    public List<Leg> legs() {
        return List.copyOf(legs);
    }

    /** The first arm of {@code side}. */
    public Optional<Arm> arm(Side side) {
        return arms.stream().filter(a -> a.side() == side).findFirst();
    }

    /** The first leg of {@code side}. */
    public Optional<Leg> leg(Side side) {
        return legs.stream().filter(l -> l.side() == side).findFirst();
    }

    /**
     * Every landmark by its name in the project's vocabulary ({@code pelvis}, {@code chest},
     * {@code head}, {@code head-top}, {@code left-clavicle}, {@code left-upper-arm},
     * {@code left-forearm}, {@code left-hand}, {@code left-hand-tip}, {@code left-thigh},
     * {@code left-shin}, {@code left-foot}, {@code left-toe}, {@code left-toe-tip} and the right
     * ones), −1 where not found; in that order.
     */
    public Map<String, Integer> landmarks() {
        Map<String, Integer> m = new LinkedHashMap<>();
        m.put("pelvis", pelvis);
        m.put("chest", chest);
        m.put("head", head);
        m.put("head-top", headTop);
        for (Side side : Side.values()) {
            Optional<Arm> a = arm(side);
            String p = side.word() + "-";
            m.put(p + "clavicle", a.map(Arm::clavicle).orElse(-1));
            m.put(p + "upper-arm", a.map(Arm::upperArm).orElse(-1));
            m.put(p + "forearm", a.map(Arm::forearm).orElse(-1));
            m.put(p + "hand", a.map(Arm::hand).orElse(-1));
            m.put(p + "hand-tip", a.map(Arm::handTip).orElse(-1));
        }
        for (Side side : Side.values()) {
            Optional<Leg> l = leg(side);
            String p = side.word() + "-";
            m.put(p + "thigh", l.map(Leg::thigh).orElse(-1));
            m.put(p + "shin", l.map(Leg::shin).orElse(-1));
            m.put(p + "foot", l.map(Leg::foot).orElse(-1));
            m.put(p + "toe", l.map(Leg::toe).orElse(-1));
            m.put(p + "toe-tip", l.map(Leg::toeTip).orElse(-1));
        }
        return m;
    }

    /** The normalised name of vertex {@code v} (side, namespace and rig prefixes dropped). */
    public String normalisedName(int v) {
        return normal[v];
    }

    /** The normalised form of a joint name, e.g. {@code mixamorig1:LeftForeArm → forearm}. */
    public static String normalise(String name) {
        return TABLE.normalise(name);
    }

    /** +1 if the name marks the left side, −1 the right, 0 if neither (or both). */
    public static int sideOfName(String name) {
        return TABLE.side(name);
    }

    /** The vertices strictly between ancestor {@code top} and {@code bottom}, from the top down. */
    public List<Integer> between(int top, int bottom) {
        List<Integer> out = new ArrayList<>();
        if (top < 0 || bottom < 0 || !isAncestor(top, bottom)) {
            return out;
        }
        for (int v = s.parent(bottom); v != top; v = s.parent(v)) {
            out.add(0, v);
        }
        return out;
    }

    /** Whether {@code a} is a proper ancestor of {@code v}. */
    public boolean isAncestor(int a, int v) {
        return s.tree().isAncestor(a, v);
    }

    /** Whether {@code v} is a twist, roll or other helper joint by name. */
    public boolean isHelper(int v) {
        for (String t : tokens.get(v)) {
            if (TABLE.helper.contains(t)) {
                return true;
            }
        }
        return false;
    }

    private Side[] sides(List<Map<String, Integer>> limbs, String middleKey) {
        Side[] sides = new Side[limbs.size()];
        for (int i = 0; i < limbs.size(); i++) {
            int vote = 0;
            for (int v : limbs.get(i).values()) {
                if (v >= 0) {
                    vote += TABLE.side(s.name(v));
                }
            }
            int middle = limbs.get(i).get(middleKey);
            sides[i] = vote > 0 ? Side.LEFT : vote < 0 ? Side.RIGHT
                    : rest[3 * middle] >= rest[0] ? Side.LEFT : Side.RIGHT;
        }
        if (sides.length == 2 && sides[0] == sides[1]) {
            // names disagree with there being two sides: posture 0 decides
            int a = limbs.get(0).get(middleKey);
            int b = limbs.get(1).get(middleKey);
            sides[0] = rest[3 * a] >= rest[3 * b] ? Side.LEFT : Side.RIGHT;
            sides[1] = sides[0] == Side.LEFT ? Side.RIGHT : Side.LEFT;
        }
        return sides;
    }

    private boolean matches(String landmark, int v) {
        return named.computeIfAbsent(landmark, this::verticesNamedLike)[v];
    }

    /** Per vertex, whether it is a joint below the root whose normalised name the landmark's pattern matches. */
    private boolean[] verticesNamedLike(String landmark) {
        boolean[] like = new boolean[s.vertexCount()];
        for (int v = 0; v < like.length; v++) {
            like[v] = !s.isEndSite(v) && s.parent(v) >= 0 && TABLE.namedLike(landmark, normal[v]);
        }
        return like;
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

    private String stem(int v) {
        StringBuilder b = new StringBuilder();
        for (String t : tokens.get(v)) {
            if (!TABLE.stemIgnore.contains(t)) {
                for (int i = 0; i < t.length(); i++) {
                    if (t.charAt(i) < '0' || t.charAt(i) > '9') {
                        b.append(t.charAt(i));
                    }
                }
            }
        }
        return b.toString();
    }

    /**
     * The joint that starts the segment ending at {@code middle}: its parent, past helpers and
     * same-stem joints that lie on the segment's line ({@code upperleg01 → upperleg02}); a same-stem
     * parent set off sideways (MakeHuman's {@code __UpLeg_L} at the pelvis's centre line above
     * {@code UpLeg_L}) is not the start of the bone.
     */
    private int upperOf(int middle) {
        int u = s.parent(middle);
        while (u >= 0 && isHelper(u) && s.parent(u) >= 0) {
            u = s.parent(u);
        }
        while (u >= 0 && s.parent(u) >= 0 && s.childCount(s.parent(u)) == 1
                && stem(s.parent(u)).equals(stem(u)) && onTheLine(s.parent(u), u, middle)) {
            u = s.parent(u);
        }
        return u;
    }

    /** Whether {@code a → b} is short (under a tenth of {@code b → c}) or within 45° of {@code b → c}. */
    private boolean onTheLine(int a, int b, int c) {
        double ab = restDistance(a, b);
        double bc = restDistance(b, c);
        if (ab < 0.1 * bc || bc == 0) {
            return true;
        }
        double dot = 0;
        for (int k = 0; k < 3; k++) {
            dot += (rest[3 * b + k] - rest[3 * a + k]) * (rest[3 * c + k] - rest[3 * b + k]);
        }
        return dot > Math.cos(Math.PI / 4) * ab * bc;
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

    private int chestOf() {
        List<Integer> tops = new ArrayList<>();
        for (Map<String, Integer> arm : armLandmarks) {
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
            lca = s.lowestCommonAncestor(lca, t);
        }
        return lca;
    }

    private int pelvisOf() {
        List<Integer> points = new ArrayList<>();
        for (Map<String, Integer> leg : legLandmarks) {
            if (leg.get("hip") >= 0) {
                points.add(leg.get("hip"));
            }
        }
        int upper = chest >= 0 ? chest : head;
        if (upper >= 0) {
            points.add(upper);
        }
        if (points.size() < 2) {
            // no legs: the topmost joint with rotation channels above the chest
            for (int v = upper; v >= 0; v = s.parent(v)) {
                if (hasRotation(v) && (s.parent(v) < 0 || !hasRotationAbove(v))) {
                    return v;
                }
            }
            return points.isEmpty() ? -1 : s.parent(points.get(0));
        }
        int lca = points.get(0);
        for (int p : points.subList(1, points.size())) {
            lca = s.lowestCommonAncestor(lca, p);
        }
        return lca;
    }

    private boolean hasRotation(int v) {
        for (int k = 0; k < s.channelCount(v); k++) {
            if (s.channel(v, k).isRotation()) {
                return true;
            }
        }
        return false;
    }

    private boolean hasRotationAbove(int v) {
        for (int p = s.parent(v); p >= 0; p = s.parent(p)) {
            if (hasRotation(p)) {
                return true;
            }
        }
        return false;
    }

    private double restDistance(int a, int b) {
        return ForwardKinematics.distance(rest, a, b);
    }

    /**
     * The End Site of the subtree of {@code top} farthest from it in posture 0, or −1; End Sites
     * within {@link #TIP_MIN} of the height of it are no tips (LaFAN1's have offset 0).
     */
    private int farthestEndSite(int top) {
        int best = -1;
        double far = TIP_MIN * s.height();
        for (int v = top + 1; v < s.vertexCount(); v++) {
            if (s.isEndSite(v) && isAncestor(top, v)) {
                double d = restDistance(top, v);
                if (d > far) {
                    far = d;
                    best = v;
                }
            }
        }
        return best;
    }

    /** The first non-helper joint below the foot on its way to {@code tip}, or −1. */
    private int toeOf(int foot, int tip) {
        if (tip < 0) {
            return -1;
        }
        List<Integer> path = between(foot, tip);
        for (int v : path) {
            if (!isHelper(v)) {
                return v;
            }
        }
        return -1;
    }

    /**
     * The head's End Site child, else the End Site at the end of a single-child chain from a child
     * of the head named like a head top ({@code HeadTop}, {@code head_end}); −1 for heads with only
     * face joints (eyes, jaw, brows are not the top of the head).
     */
    private int headTopOf() {
        if (head < 0) {
            return -1;
        }
        for (int k = 0; k < s.childCount(head); k++) {
            if (s.isEndSite(s.child(head, k)) && s.boneLength(s.child(head, k)) > TIP_MIN * s.height()) {
                return s.child(head, k);
            }
        }
        for (int k = 0; k < s.childCount(head); k++) {
            int c = s.child(head, k);
            if (!(normal[c].contains("top") || normal[c].contains("head") || normal[c].contains("end"))) {
                continue;
            }
            while (!s.isEndSite(c) && s.childCount(c) == 1) {
                c = s.child(c, 0);
            }
            if (s.isEndSite(c) && restDistance(head, c) > TIP_MIN * s.height()) {
                return c;
            }
        }
        return -1;
    }
}
