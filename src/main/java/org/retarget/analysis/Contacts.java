package org.retarget.analysis;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.stream.IntStream;
import org.retarget.skeleton.BodyMap;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * Contacts in a motion: pairs of vertices (joints and End Sites) of contact-prone body parts that
 * come within a threshold distance of each other, reported as spans of frames. This is what
 * distance-based retargeting should keep and angle transfer loses (METHOD.md).
 *
 * <h2>Which vertices are contact-prone</h2>
 * First by the project's one body-part vocabulary, {@link BodyMap} (the landmarks the joint
 * correspondence and the {@code --scale} groups use): the subtree of each hand is HAND, of each foot
 * FOOT, of the head HEAD, and each shin joint KNEE. Where that finds nothing, a vertex belongs to a
 * {@link ContactPart} by its name, whatever the naming convention (CMU
 * MotionBuilder and 3dsMax style, ASF names, Daz, Mixamo {@code mixamorig:}, Perception Neuron,
 * Rokoko, …): the name is split into lower-case words at separators, case changes and digits,
 * namespaces before {@code :} dropped; torso words (spine, chest, neck, back, hip, pelvis, shoulder,
 * clavicle, collar) and thigh words (upleg, thigh, femur) give no part; hand, wrist, finger, thumb,
 * index, middle, ring, pinky, palm, carpal give {@link ContactPart#HAND}; head, skull give HEAD;
 * knee, leg (the lower leg), shin, calf, tibia give KNEE; foot, ankle, toe, heel, ball give FOOT.
 * Face and tail words (eye, jaw, tongue, lip, brow, cheek, nose, ear, mouth, chin, tail, …) exclude
 * a vertex. End Sites carry their parent's name ({@code <parent>_End}) and so its part.
 *
 * <p>Where the names say nothing, the tree's shape decides: the pelvis hub is the first vertex below
 * the root with two or more children; its largest child subtree is the upper body, the others are
 * legs; the chest hub is where the upper body, followed along its largest subtree, first branches
 * three ways (else two); of the chest hub's child subtrees the head chain is the odd one out when
 * the other two (the arms, a mirrored pair) have equal sizes, else the one reaching furthest along
 * the pelvis→chest direction in the rest pose; the others are arms. Every leaf (End
 * Site or childless joint) and its parent are then HAND on an arm, HEAD on the head chain and FOOT on
 * a leg; on a leg the vertex half-way along the bone length from the leg's top to its leaf is KNEE.
 *
 * <h2>Which pairs count</h2>
 * Both vertices contact-prone, at least {@link ContactOptions#minBonesApart()} tree edges apart
 * (zero-length bones count as edges), and not of the same part instance: vertices of one part
 * connected through parent links (one hand with its fingers, one foot with its toes) never touch
 * each other here.
 *
 * <p>Lengths are in the motion's unit; frames are counted from 0.
 */
public final class Contacts {
    private static final Set<String> TORSO_WORDS = Set.of("spine", "chest", "neck", "back", "torso",
            "abdomen", "pelvis", "hip", "hips", "shoulder", "clavicle", "collar", "waist", "root", "lowerback",
            "upperback", "thorax", "ab");
    private static final Set<String> THIGH_WORDS = Set.of("upleg", "upperleg", "thigh", "femur", "uleg",
            "hipjoint");
    private static final Set<String> HAND_WORDS = Set.of("hand", "wrist", "finger", "fingers", "thumb",
            "index", "middle", "mid", "ring", "pinky", "pinkie", "little", "palm", "carpal", "metacarpal");
    private static final Set<String> HEAD_WORDS = Set.of("head", "skull", "headtop", "headend");
    private static final Set<String> KNEE_WORDS = Set.of("knee", "leg", "lowleg", "lowerleg", "loleg",
            "shin", "calf", "tibia");
    private static final Set<String> FOOT_WORDS = Set.of("foot", "feet", "ankle", "toe", "toes", "heel",
            "ball", "tarsal", "metatarsal", "toebase");
    /** Face and tail words: such a vertex never counts (prefix match). */
    private static final List<String> EXCLUDED_PREFIXES = List.of("eye", "jaw", "tongue", "lip", "brow",
            "cheek", "nose", "nasolabial", "mouth", "teeth", "tooth", "chin", "tail", "face", "hair", "squint");
    private static final Set<String> EXCLUDED_WORDS = Set.of("ear", "lid", "ears");

    private Contacts() {
    }

    /**
     * The contact-prone part of every vertex, by name and, where the name says nothing, by the
     * vertex's role in the tree (see the class comment).
     */
    public static ContactPart[] parts(Skeleton s) {
        int n = s.vertexCount();
        ContactPart[] parts = new ContactPart[n];
        boolean[] excluded = new boolean[n];
        ContactPart[] landmarks = partsByLandmarks(s);
        for (int v = 0; v < n; v++) {
            excluded[v] = isExcludedName(s.name(v));
            parts[v] = excluded[v] ? ContactPart.NONE
                    : landmarks[v] != ContactPart.NONE ? landmarks[v] : partByName(s.name(v));
        }
        ContactPart[] roles = partsByTreeRole(s);
        for (int v = 0; v < n; v++) {
            if (parts[v] == ContactPart.NONE && !excluded[v] && !saysTorsoOrThigh(s.name(v))) {
                parts[v] = roles[v];
            }
        }
        return parts;
    }

    /**
     * The parts the project's body-part vocabulary ({@link BodyMap}) finds: the subtrees of the hands
     * and the feet, of the head, and each knee (the shin joint); NONE elsewhere.
     */
    static ContactPart[] partsByLandmarks(Skeleton s) {
        ContactPart[] parts = new ContactPart[s.vertexCount()];
        Arrays.fill(parts, ContactPart.NONE);
        BodyMap map = BodyMap.of(s);
        for (BodyMap.Arm arm : map.arms()) {
            markSubtree(s, arm.hand(), ContactPart.HAND, parts);
        }
        for (BodyMap.Leg leg : map.legs()) {
            markSubtree(s, leg.foot(), ContactPart.FOOT, parts);
            if (leg.shin() >= 0) {
                parts[leg.shin()] = ContactPart.KNEE;
            }
        }
        markSubtree(s, map.head(), ContactPart.HEAD, parts);
        return parts;
    }

    private static void markSubtree(Skeleton s, int top, ContactPart part, ContactPart[] parts) {
        if (top < 0) {
            return;
        }
        parts[top] = part;
        for (int v = top + 1; v < s.vertexCount(); v++) {
            int p = s.parent(v);
            if (p >= top && parts[p] == part && isInSubtree(s, v, top)) {
                parts[v] = part;
            }
        }
    }

    /** The part a vertex name alone implies, or {@link ContactPart#NONE}. */
    public static ContactPart partByName(String name) {
        List<String> words = words(name);
        if (isExcluded(words)) {
            return ContactPart.NONE;
        }
        String joined = String.join("", words);
        for (String w : words) {
            if (TORSO_WORDS.contains(w)) {
                return ContactPart.NONE;
            }
        }
        for (String t : THIGH_WORDS) {
            if (joined.contains(t)) {
                return ContactPart.NONE;
            }
        }
        if (anyWord(words, HEAD_WORDS) && !joined.contains("forehead")) {
            return ContactPart.HEAD;
        }
        if (anyWord(words, HAND_WORDS) || joined.contains("hand") || joined.contains("finger")
                || joined.contains("thumb") || joined.contains("wrist")) {
            return ContactPart.HAND;
        }
        if (anyWord(words, FOOT_WORDS) || joined.contains("foot") || joined.contains("toe")
                || joined.contains("ankle") || joined.contains("tarsal")) {
            return ContactPart.FOOT;
        }
        if (anyWord(words, KNEE_WORDS) || joined.contains("leg") || joined.contains("knee")
                || joined.contains("shin") || joined.contains("calf") || joined.contains("tibia")) {
            return ContactPart.KNEE;
        }
        return ContactPart.NONE;
    }

    /**
     * The part instance of every vertex: vertices of one part connected through parent links (one
     * hand with its fingers) share the number, the smallest vertex index among them; a vertex of no
     * part is its own instance.
     */
    public static int[] partInstances(Skeleton s) {
        ContactPart[] parts = parts(s);
        int n = s.vertexCount();
        int[] component = new int[n];
        for (int v = 0; v < n; v++) {
            int p = s.parent(v);
            component[v] = p >= 0 && parts[v] != ContactPart.NONE && parts[p] == parts[v] ? component[p] : v;
        }
        return component;
    }

    /**
     * The candidate pairs {@code {a, b}} with {@code a < b}: both contact-prone, of different part
     * instances, at least {@code minBonesApart} edges apart; as two parallel arrays
     * {@code {a[], b[]}} (8 bytes a pair: a rig of thousands of finger joints has millions).
     */
    public static int[][] candidatePairs(Skeleton s, int minBonesApart) {
        ContactPart[] parts = parts(s);
        int[] component = partInstances(s);
        int[] prone = IntStream.range(0, s.vertexCount()).filter(v -> parts[v] != ContactPart.NONE).toArray();
        long count = 0;
        for (int i = 0; i < prone.length; i++) {
            for (int j = i + 1; j < prone.length; j++) {
                if (isCandidate(s, component, prone[i], prone[j], minBonesApart)) {
                    count++;
                }
            }
        }
        if (count > Integer.MAX_VALUE - 16) {
            throw new IllegalArgumentException("the skeleton has " + count + " pairs of contact-prone vertices, more"
                    + " than " + (Integer.MAX_VALUE - 16));
        }
        int[] a = new int[(int) count];
        int[] b = new int[(int) count];
        int k = 0;
        for (int i = 0; i < prone.length; i++) {
            for (int j = i + 1; j < prone.length; j++) {
                if (isCandidate(s, component, prone[i], prone[j], minBonesApart)) {
                    a[k] = prone[i];
                    b[k] = prone[j];
                    k++;
                }
            }
        }
        return new int[][] {a, b};
    }

    private static boolean isCandidate(Skeleton s, int[] component, int a, int b, int minBonesApart) {
        return component[a] != component[b] && s.tree().edges(a, b) >= minBonesApart;
    }

    /** The absolute contact threshold: {@code options.thresholdFraction() × s.height()}. */
    public static double threshold(Skeleton s, ContactOptions options) {
        return options.thresholdFraction() * s.height();
    }

    /** Contact spans of {@code motion} with the default options, streaming over frames. */
    public static List<ContactSpan> detect(Motion motion) {
        return detect(motion, ContactOptions.defaults());
    }

    /**
     * Contact spans of {@code motion}, computing forward kinematics frame by frame (memory does not
     * grow with the frame count). Sorted by first frame, then by vertex pair.
     */
    public static List<ContactSpan> detect(Motion motion, ContactOptions options) {
        Skeleton s = motion.skeleton();
        Detector d = new Detector(s, options);
        ForwardKinematics fk = new ForwardKinematics(s);
        double[] row = new double[s.channelCount()];
        for (int t = 0; t < motion.frameCount(); t++) {
            d.accept(fk.compute(motion.copyFrame(t, row)).positions(), 0, t);
        }
        return d.finish();
    }

    /**
     * Contact spans from precomputed positions, {@code frames × vertices × 3} as given by
     * {@link ForwardKinematics#positionsOfAllFrames(Motion)}.
     */
    public static List<ContactSpan> detect(Skeleton s, double[] positions, ContactOptions options) {
        int stride = 3 * s.vertexCount();
        if (positions.length % stride != 0) {
            throw new IllegalArgumentException("positions hold " + positions.length
                    + " values, not a multiple of 3 × " + s.vertexCount() + " vertices");
        }
        Detector d = new Detector(s, options);
        for (int t = 0; t < positions.length / stride; t++) {
            d.accept(positions, t * stride, t);
        }
        return d.finish();
    }

    /**
     * The distance of a span's vertex pair over the span's frames in {@code other}, a motion of the
     * same topology (a transfer or retargeting of the motion the span was detected in).
     */
    public static PairDistance measure(ContactSpan span, Motion other) {
        Skeleton s = other.skeleton();
        checkPair(span, s);
        if (span.lastFrame() >= other.frameCount()) {
            throw new IllegalArgumentException("span ends at frame " + span.lastFrame() + " but the motion has "
                    + other.frameCount() + " frames");
        }
        ForwardKinematics fk = new ForwardKinematics(s);
        double[] row = new double[s.channelCount()];
        double min = Double.POSITIVE_INFINITY;
        double max = 0;
        double sum = 0;
        int minFrame = span.firstFrame();
        for (int t = span.firstFrame(); t <= span.lastFrame(); t++) {
            double d = distance(fk.compute(other.copyFrame(t, row)).positions(), 0, span.vertexA(), span.vertexB());
            sum += d;
            max = Math.max(max, d);
            if (d < min) {
                min = d;
                minFrame = t;
            }
        }
        return new PairDistance(min, sum / span.frameCount(), max, minFrame);
    }

    /**
     * {@link #measure(ContactSpan, Motion)} for each span, in order, with forward kinematics once per
     * frame for all spans (not once per span and frame).
     */
    public static List<PairDistance> measure(List<ContactSpan> spans, Motion other) {
        Skeleton s = other.skeleton();
        int lastFrame = -1;
        for (ContactSpan span : spans) {
            checkPair(span, s);
            lastFrame = Math.max(lastFrame, span.lastFrame());
        }
        if (lastFrame >= other.frameCount()) {
            throw new IllegalArgumentException("span ends at frame " + lastFrame + " but the motion has "
                    + other.frameCount() + " frames");
        }
        // spans by first frame; the active ones are swept along
        Integer[] order = new Integer[spans.size()];
        for (int i = 0; i < order.length; i++) {
            order[i] = i;
        }
        Arrays.sort(order, Comparator.comparingInt(i -> spans.get(i).firstFrame()));
        double[] min = new double[order.length];
        double[] max = new double[order.length];
        double[] sum = new double[order.length];
        int[] minFrame = new int[order.length];
        Arrays.fill(min, Double.POSITIVE_INFINITY);
        ForwardKinematics fk = new ForwardKinematics(s);
        double[] row = new double[s.channelCount()];
        List<Integer> active = new ArrayList<>();
        int next = 0;
        for (int t = 0; t <= lastFrame; t++) {
            while (next < order.length && spans.get(order[next]).firstFrame() == t) {
                active.add(order[next++]);
            }
            final int frame = t;
            active.removeIf(i -> spans.get(i).lastFrame() < frame);
            if (active.isEmpty()) {
                continue;
            }
            double[] x = fk.compute(other.copyFrame(t, row)).positions();
            for (int i : active) {
                ContactSpan span = spans.get(i);
                double d = distance(x, 0, span.vertexA(), span.vertexB());
                sum[i] += d;
                max[i] = Math.max(max[i], d);
                if (d < min[i]) {
                    min[i] = d;
                    minFrame[i] = t;
                }
            }
        }
        List<PairDistance> result = new ArrayList<>(spans.size());
        for (int i = 0; i < spans.size(); i++) {
            result.add(new PairDistance(min[i], sum[i] / spans.get(i).frameCount(), max[i], minFrame[i]));
        }
        return result;
    }

    /**
     * One span per contact episode: spans whose vertices belong to the same two part instances (say
     * the left hand and the head) and whose frames overlap or touch are one episode; it is reported
     * by the span of its closest pair, widened to the episode's first and last frame. Sorted by first
     * frame.
     */
    public static List<ContactSpan> episodes(List<ContactSpan> spans, Skeleton s) {
        int[] instance = partInstances(s);
        List<ContactSpan> sorted = new ArrayList<>(spans);
        sorted.sort(Comparator.comparingInt(ContactSpan::firstFrame));
        // per pair of part instances, in first-frame order: merge while the next starts by last + 1
        Map<Long, List<Integer>> byParts = new HashMap<>();
        for (int i = 0; i < sorted.size(); i++) {
            byParts.computeIfAbsent(instancePair(instance, sorted.get(i)), k -> new ArrayList<>()).add(i);
        }
        ContactSpan[] episodeAt = new ContactSpan[sorted.size()];
        for (List<Integer> group : byParts.values()) {
            int k = 0;
            while (k < group.size()) {
                int seed = group.get(k);
                ContactSpan best = sorted.get(seed);
                int first = best.firstFrame();
                int last = best.lastFrame();
                for (k++; k < group.size() && sorted.get(group.get(k)).firstFrame() <= last + 1; k++) {
                    ContactSpan c = sorted.get(group.get(k));
                    last = Math.max(last, c.lastFrame());
                    if (c.minDistance() < best.minDistance()) {
                        best = c;
                    }
                }
                episodeAt[seed] = new ContactSpan(best.vertexA(), best.vertexB(), best.nameA(), best.nameB(), first,
                        last, best.minDistance(), best.minFrame());
            }
        }
        List<ContactSpan> result = new ArrayList<>();
        for (ContactSpan e : episodeAt) {
            if (e != null) {
                result.add(e);
            }
        }
        return List.copyOf(result);
    }

    private static long instancePair(int[] instance, ContactSpan c) {
        int a = instance[c.vertexA()];
        int b = instance[c.vertexB()];
        return ((long) Math.min(a, b) << 32) | Math.max(a, b);
    }

    /**
     * The frames of the spans' closest approaches ({@link ContactSpan#minFrame()}), without repeats,
     * sorted: the key frames to show.
     */
    public static int[] keyFrames(List<ContactSpan> spans) {
        return spans.stream().mapToInt(ContactSpan::minFrame).distinct().sorted().toArray();
    }

    private static void checkPair(ContactSpan span, Skeleton s) {
        int n = s.vertexCount();
        if (span.vertexA() >= n || span.vertexB() >= n || !s.name(span.vertexA()).equals(span.nameA())
                || !s.name(span.vertexB()).equals(span.nameB())) {
            throw new IllegalArgumentException("the motion has no vertices " + span.nameA() + " and " + span.nameB()
                    + " at " + span.vertexA() + " and " + span.vertexB() + "; is its skeleton of the same topology?");
        }
    }

    private static double distance(double[] x, int offset, int a, int b) {
        double dx = x[offset + 3 * a] - x[offset + 3 * b];
        double dy = x[offset + 3 * a + 1] - x[offset + 3 * b + 1];
        double dz = x[offset + 3 * a + 2] - x[offset + 3 * b + 2];
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    /** Lower-case words of a name: namespace dropped, split at separators, case changes and digits. */
    static List<String> words(String name) {
        String base = name;
        int colon = base.lastIndexOf(':');
        if (colon >= 0) {
            base = base.substring(colon + 1);
        }
        List<String> words = new ArrayList<>();
        StringBuilder w = new StringBuilder();
        for (int i = 0; i < base.length(); i++) {
            char c = base.charAt(i);
            if (!Character.isLetter(c)) {
                flush(w, words);
                continue;
            }
            boolean boundary = w.length() > 0 && Character.isUpperCase(c)
                    && (Character.isLowerCase(base.charAt(i - 1))
                        || i + 1 < base.length() && Character.isLowerCase(base.charAt(i + 1)));
            if (boundary) {
                flush(w, words);
            }
            w.append(c);
        }
        flush(w, words);
        return words;
    }

    private static void flush(StringBuilder w, List<String> words) {
        if (w.length() > 0) {
            words.add(w.toString().toLowerCase(Locale.ROOT));
            w.setLength(0);
        }
    }

    private static boolean anyWord(List<String> words, Set<String> set) {
        for (String w : words) {
            if (set.contains(w)) {
                return true;
            }
        }
        return false;
    }

    private static boolean isExcludedName(String name) {
        return isExcluded(words(name));
    }

    private static boolean isExcluded(List<String> words) {
        for (String w : words) {
            if (EXCLUDED_WORDS.contains(w)) {
                return true;
            }
            for (String prefix : EXCLUDED_PREFIXES) {
                if (w.startsWith(prefix)) {
                    return true;
                }
            }
        }
        return false;
    }

    private static boolean saysTorsoOrThigh(String name) {
        List<String> words = words(name);
        String joined = String.join("", words);
        for (String w : words) {
            if (TORSO_WORDS.contains(w)) {
                return true;
            }
        }
        for (String t : THIGH_WORDS) {
            if (joined.contains(t)) {
                return true;
            }
        }
        return false;
    }

    /** Parts by the tree's shape alone (see the class comment); NONE where it says nothing. */
    static ContactPart[] partsByTreeRole(Skeleton s) {
        int n = s.vertexCount();
        ContactPart[] roles = new ContactPart[n];
        Arrays.fill(roles, ContactPart.NONE);
        int[] sizes = subtreeSizes(s);
        double[] rest = s.restPositions();
        for (int root = 0; root < n; root++) {
            if (s.parent(root) >= 0) {
                continue;
            }
            int pelvis = root;
            while (s.childCount(pelvis) == 1) {
                pelvis = s.child(pelvis, 0);
            }
            if (s.childCount(pelvis) < 2) {
                continue;
            }
            int upper = largestChild(s, pelvis, sizes);
            for (int k = 0; k < s.childCount(pelvis); k++) {
                int c = s.child(pelvis, k);
                if (c != upper) {
                    markLeg(s, c, rest, roles);
                }
            }
            int chest = chestHub(s, upper, sizes);
            if (chest < 0) {
                continue;
            }
            int head = oddOneOut(s, chest, sizes);
            if (head < 0) {
                double[] up = direction(rest, pelvis, chest);
                double best = Double.NEGATIVE_INFINITY;
                for (int k = 0; k < s.childCount(chest); k++) {
                    int c = s.child(chest, k);
                    double along = farthestAlong(s, c, rest, chest, up);
                    if (along > best) {
                        best = along;
                        head = c;
                    }
                }
            }
            for (int k = 0; k < s.childCount(chest); k++) {
                int c = s.child(chest, k);
                markLeaves(s, c, c == head ? ContactPart.HEAD : ContactPart.HAND, roles);
            }
        }
        return roles;
    }

    /**
     * Of three child subtrees of the chest hub, the one whose size differs when the other two (the
     * arms, a mirrored pair) have equal sizes; −1 when that does not single one out.
     */
    private static int oddOneOut(Skeleton s, int hub, int[] sizes) {
        if (s.childCount(hub) != 3) {
            return -1;
        }
        int a = s.child(hub, 0);
        int b = s.child(hub, 1);
        int c = s.child(hub, 2);
        if (sizes[a] == sizes[b] && sizes[c] != sizes[a]) {
            return c;
        }
        if (sizes[a] == sizes[c] && sizes[b] != sizes[a]) {
            return b;
        }
        if (sizes[b] == sizes[c] && sizes[a] != sizes[b]) {
            return a;
        }
        return -1;
    }

    private static int[] subtreeSizes(Skeleton s) {
        int n = s.vertexCount();
        int[] sizes = new int[n];
        for (int v = n - 1; v >= 0; v--) {
            sizes[v]++;
            if (s.parent(v) >= 0) {
                sizes[s.parent(v)] += sizes[v];
            }
        }
        return sizes;
    }

    private static int largestChild(Skeleton s, int v, int[] sizes) {
        int best = s.child(v, 0);
        for (int k = 1; k < s.childCount(v); k++) {
            if (sizes[s.child(v, k)] > sizes[best]) {
                best = s.child(v, k);
            }
        }
        return best;
    }

    /** First vertex with ≥ 3 children following the largest subtree from {@code top}; else the first with 2. */
    private static int chestHub(Skeleton s, int top, int[] sizes) {
        int firstFork = -1;
        for (int v = top; s.childCount(v) > 0; v = largestChild(s, v, sizes)) {
            if (s.childCount(v) >= 3) {
                return v;
            }
            if (s.childCount(v) == 2 && firstFork < 0) {
                firstFork = v;
            }
        }
        return firstFork;
    }

    private static double[] direction(double[] rest, int from, int to) {
        double[] d = new double[3];
        double len = 0;
        for (int a = 0; a < 3; a++) {
            d[a] = rest[3 * to + a] - rest[3 * from + a];
            len += d[a] * d[a];
        }
        len = Math.sqrt(len);
        if (len == 0) {
            return new double[] {0, 1, 0};
        }
        for (int a = 0; a < 3; a++) {
            d[a] /= len;
        }
        return d;
    }

    /** The largest rest-pose displacement along {@code up} from {@code hub} over the subtree of {@code top}. */
    private static double farthestAlong(Skeleton s, int top, double[] rest, int hub, double[] up) {
        double best = Double.NEGATIVE_INFINITY;
        for (int v = top; v < s.vertexCount() && isInSubtree(s, v, top); v++) {
            double along = 0;
            for (int a = 0; a < 3; a++) {
                along += (rest[3 * v + a] - rest[3 * hub + a]) * up[a];
            }
            best = Math.max(best, along);
        }
        return best;
    }

    private static boolean isInSubtree(Skeleton s, int v, int top) {
        for (int p = v; p >= top; p = s.parent(p)) {
            if (p == top) {
                return true;
            }
        }
        return false;
    }

    /** Depth-first order keeps a subtree contiguous: {@code top} and the vertices after it that descend from it. */
    private static void markLeaves(Skeleton s, int top, ContactPart part, ContactPart[] roles) {
        for (int v = top; v < s.vertexCount() && isInSubtree(s, v, top); v++) {
            if (s.childCount(v) == 0) {
                roles[v] = part;
                if (v != top && s.parent(v) >= 0) {
                    roles[s.parent(v)] = part;
                }
            }
        }
    }

    private static void markLeg(Skeleton s, int top, double[] rest, ContactPart[] roles) {
        markLeaves(s, top, ContactPart.FOOT, roles);
        for (int v = top; v < s.vertexCount() && isInSubtree(s, v, top); v++) {
            if (s.childCount(v) != 0) {
                continue;
            }
            List<Integer> path = new ArrayList<>();
            for (int p = v; p != s.parent(top); p = s.parent(p)) {
                path.add(0, p);
            }
            double total = 0;
            for (int i = 1; i < path.size(); i++) {
                total += s.boneLength(path.get(i));
            }
            double along = 0;
            int knee = -1;
            double bestGap = Double.POSITIVE_INFINITY;
            for (int i = 1; i < path.size() - 1; i++) {
                along += s.boneLength(path.get(i));
                double gap = Math.abs(along - total / 2);
                if (gap < bestGap) {
                    bestGap = gap;
                    knee = path.get(i);
                }
            }
            if (knee >= 0 && roles[knee] == ContactPart.NONE) {
                roles[knee] = ContactPart.KNEE;
            }
        }
    }

    /** Streaming span builder over frames. */
    /**
     * Follows every candidate pair through the frames; only pairs in an open span hold state (a map
     * from pair index to its span so far), so memory is the pairs' 8 bytes each plus the contacts.
     */
    private static final class Detector {
        private final Skeleton skeleton;
        private final int[] a;
        private final int[] b;
        private final double threshold;
        private final int gap;
        /** Open spans by pair index: first frame, last frame in contact, frame of the minimum. */
        private final Map<Integer, OpenSpan> open = new HashMap<>();
        private final List<ContactSpan> spans = new ArrayList<>();

        private static final class OpenSpan {
            final int first;
            int lastIn;
            double minD;
            int minT;

            OpenSpan(int t, double d) {
                first = t;
                lastIn = t;
                minD = d;
                minT = t;
            }
        }

        Detector(Skeleton s, ContactOptions options) {
            this.skeleton = s;
            int[][] pairs = candidatePairs(s, options.minBonesApart());
            a = pairs[0];
            b = pairs[1];
            threshold = threshold(s, options);
            gap = options.mergeGapFrames();
        }

        void accept(double[] x, int offset, int t) {
            for (int i = 0; i < a.length; i++) {
                double d = distance(x, offset, a[i], b[i]);
                if (d >= threshold) {
                    continue;
                }
                OpenSpan span = open.get(i);
                if (span != null && t - span.lastIn - 1 > gap) {
                    close(i, span);
                    span = null;
                }
                if (span == null) {
                    open.put(i, new OpenSpan(t, d));
                    continue;
                }
                if (d < span.minD) {
                    span.minD = d;
                    span.minT = t;
                }
                span.lastIn = t;
            }
        }

        private void close(int i, OpenSpan span) {
            spans.add(new ContactSpan(a[i], b[i], skeleton.name(a[i]), skeleton.name(b[i]), span.first, span.lastIn,
                    span.minD, span.minT));
            open.remove(i);
        }

        List<ContactSpan> finish() {
            for (Map.Entry<Integer, OpenSpan> e : List.copyOf(open.entrySet())) {
                close(e.getKey(), e.getValue());
            }
            spans.sort(Comparator.comparingInt(ContactSpan::firstFrame).thenComparingInt(ContactSpan::vertexA)
                    .thenComparingInt(ContactSpan::vertexB));
            return List.copyOf(spans);
        }
    }
}
