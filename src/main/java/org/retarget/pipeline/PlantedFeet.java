package org.retarget.pipeline;

import java.util.Arrays;
import org.retarget.skeleton.BodyMap;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * Planted feet of a source motion (for {@link DgpSettings#footWeight()}; not in the paper, whose
 * instance has no ground or foot terms: the rescaled distances between the hands and the feet then
 * move feet that stand still in the source).
 *
 * <p>Foot vertices: the non-root vertices of the body whose rest height (posture 0, along the up axis)
 * is within {@value #FOOT_BAND} × height of the body's lowest vertex — on a CMU skeleton the ankles, toe
 * joints and toe End Sites. The body is every vertex but the proper ancestors of the joint that carries
 * the clip's translation ({@link RootTranslation#translatedJoint}): a still {@code joint_Root} at the
 * floor's origin only places the clip. How planted
 * vertex f is at frame t is a weight in [0, 1], the product of two ramps (continuous, so the foot
 * terms fade in and out instead of switching the objective from one frame to the next):
 * <pre>  w = r(s / (SPEED·h)) · r(z / (LOW_BAND·h)),   r(q) = clamp(2 − q, 0, 1),</pre>
 * with s the source vertex's displacement since the previous frame (frame 0: to the next) and z its
 * height above its own lowest height over the clip: 1 while it moves less than {@value #SPEED} × h
 * per frame within {@value #LOW_BAND} × h of its lowest point, 0 beyond twice either. Immutable.
 */
public final class PlantedFeet {
    /** Foot vertices lie within this fraction of the height above the lowest rest vertex. */
    public static final double FOOT_BAND = 0.1;
    /** A planted vertex moves less than this fraction of the height per frame. */
    public static final double SPEED = 0.002;
    /** A planted vertex is within this fraction of the height of its lowest height in the clip. */
    public static final double LOW_BAND = 0.03;

    private final int[] vertices;
    private final double[] weights;
    private final int frames;

    private PlantedFeet(int[] vertices, double[] weights, int frames) {
        this.vertices = vertices;
        this.weights = weights;
        this.frames = frames;
    }

    /** The vertices of the subtrees of the feet {@link BodyMap} finds, ascending; empty without feet. */
    static int[] footSubtrees(Skeleton s) {
        boolean[] in = new boolean[s.vertexCount()];
        for (BodyMap.Leg leg : BodyMap.of(s).legs()) {
            if (leg.foot() >= 0) {
                in[leg.foot()] = true;
            }
        }
        for (int v = 0; v < s.vertexCount(); v++) {
            if (s.parent(v) >= 0 && in[s.parent(v)]) {
                in[v] = true;
            }
        }
        int[] out = new int[s.vertexCount()];
        int k = 0;
        for (int v = 0; v < in.length; v++) {
            if (in[v]) {
                out[k++] = v;
            }
        }
        return Arrays.copyOf(out, k);
    }

    private static boolean containsAll(int[] sorted, int[] values) {
        for (int v : values) {
            if (Arrays.binarySearch(sorted, v) < 0) {
                return false;
            }
        }
        return true;
    }

    /**
     * The planted feet of {@code source} whose up axis is {@code up} (0, 1, 2 for x, y, z): the body's
     * vertices within {@value #FOOT_BAND} of the height above its lowest point in posture 0, or, where
     * that band holds none or any vertex outside the feet {@link BodyMap} finds (a rest pose that lies
     * down), those feet's subtrees.
     */
    public static PlantedFeet of(Motion source, int up) {
        if (up < 0 || up > 2) {
            throw new IllegalArgumentException("up axis must be 0, 1 or 2, was " + up);
        }
        Skeleton s = source.skeleton();
        int n = s.vertexCount();
        double height = s.height();
        double[] rest = s.restPositions();
        boolean[] above = EditReach.aboveBody(s, RootTranslation.translatedJoint(source));
        boolean[] placement = above != null ? above : new boolean[n];
        double lowest = Double.POSITIVE_INFINITY;
        for (int v = 0; v < n; v++) {
            if (!placement[v]) {
                lowest = Math.min(lowest, rest[3 * v + up]);
            }
        }
        int[] feet = new int[n];
        int k = 0;
        for (int v = 0; v < n; v++) {
            if (s.parent(v) >= 0 && !placement[v] && rest[3 * v + up] <= lowest + FOOT_BAND * height) {
                feet[k++] = v;
            }
        }
        feet = Arrays.copyOf(feet, k);
        int[] anatomical = footSubtrees(s);
        if (anatomical.length > 0 && (k == 0 || !containsAll(anatomical, feet))) {
            // a rest pose that does not stand (LaFAN1 and Rokoko rigs lie at posture 0): its lowest
            // band holds hands and spine, not feet; the feet are the subtrees of the feet found by BodyMap
            feet = anatomical;
            k = feet.length;
        }
        int frames = source.frameCount();
        // only the foot vertices' positions are kept: 3k numbers per frame, not 3n
        double[] x = new double[frames * 3 * k];
        ForwardKinematics fk = new ForwardKinematics(s);
        int[] path = ForwardKinematics.pathsTo(s, feet);
        double[] row = new double[s.channelCount()];
        double[] minUp = new double[k];
        Arrays.fill(minUp, Double.POSITIVE_INFINITY);
        for (int t = 0; t < frames; t++) {
            double[] p = fk.compute(source.copyFrame(t, row), path).positions();
            for (int i = 0; i < k; i++) {
                System.arraycopy(p, 3 * feet[i], x, 3 * (t * k + i), 3);
                minUp[i] = Math.min(minUp[i], p[3 * feet[i] + up]);
            }
        }
        double[] weights = new double[frames * k];
        for (int t = 0; t < frames; t++) {
            int other = t > 0 ? t - 1 : Math.min(1, frames - 1);
            for (int i = 0; i < k; i++) {
                int a = 3 * (t * k + i);
                int b = 3 * (other * k + i);
                double dx = x[a] - x[b];
                double dy = x[a + 1] - x[b + 1];
                double dz = x[a + 2] - x[b + 2];
                double speed = Math.sqrt(dx * dx + dy * dy + dz * dz);
                weights[t * k + i] = ramp(speed / (SPEED * height)) * ramp((x[a + up] - minUp[i]) / (LOW_BAND * height));
            }
        }
        return new PlantedFeet(feet, weights, frames);
    }

    /** clamp(2 − q, 0, 1). */
    static double ramp(double q) {
        return Math.max(0, Math.min(1, 2 - q));
    }

    /** The foot vertices, in depth-first order (a copy). */
    public int[] vertices() {
        return vertices.clone();
    }

    /** Number of foot vertices. */
    public int count() {
        return vertices.length;
    }

    /** Foot vertex {@code i}. */
    public int vertex(int i) {
        return vertices[i];
    }

    /** How planted foot vertex {@code i} is at frame {@code t}: in [0, 1], 0 when it is not. */
    public double weight(int t, int i) {
        if (t < 0 || t >= frames) {
            throw new IndexOutOfBoundsException("frame " + t + " of " + frames);
        }
        return weights[t * vertices.length + i];
    }
}
