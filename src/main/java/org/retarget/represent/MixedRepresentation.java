package org.retarget.represent;

import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * The mixed representation ρ′ of a motion (Section III, the function ρ′ after Fig. 1): per frame,
 * the channel values (Euler angles, and position channels where present) of the vertices in R, and
 * (ζ_v, ω_v) of every other vertex, joints and End Sites alike (End Sites are vertices of G: the
 * finger tips, toes and head top that touch). Angles in radians. Immutable.
 *
 * <p>ρ′ fixes positions, not rotations: the twist of each bone about its own axis is not
 * represented. {@link #positions} rebuilds the positions with NeRF.
 */
public final class MixedRepresentation {
    private final AncestorChains chains;
    private final double frameTimeSeconds;
    private final int frameCount;
    /** The motion's rows; only the channels of vertices in R belong to ρ′. */
    private final double[] rows;
    private final double[] zeta;
    private final double[] omega;

    private MixedRepresentation(AncestorChains chains, double frameTimeSeconds, int frameCount, double[] rows,
            double[] zeta, double[] omega) {
        this.chains = chains;
        this.frameTimeSeconds = frameTimeSeconds;
        this.frameCount = frameCount;
        this.rows = rows;
        this.zeta = zeta;
        this.omega = omega;
    }

    /** ρ′ of every frame of {@code motion}, bone lengths from {@link BoneLengths#of(Motion)}. */
    public static MixedRepresentation of(Motion motion, AncestorRule rule) {
        Skeleton s = motion.skeleton();
        AncestorChains chains = AncestorChains.of(s, BoneLengths.of(motion).lengths(), rule);
        int n = s.vertexCount();
        int frames = motion.frameCount();
        double[] z = new double[frames * n];
        double[] w = new double[frames * n];
        AngleExtractor extractor = new AngleExtractor(chains);
        double[] row = new double[s.channelCount()];
        for (int t = 0; t < frames; t++) {
            extractor.extract(motion.copyFrame(t, row), z, w, t * n);
        }
        return new MixedRepresentation(chains, motion.frameTimeSeconds(), frames, motion.values(), z, w);
    }

    /**
     * ρ′ from its parts (used by {@link RepresentationCsv#read}); the arrays are owned by the result.
     * {@code rows} holds frame rows of which only the channels of vertices in R are read.
     */
    static MixedRepresentation ofParts(AncestorChains chains, int frameCount, double[] rows, double[] zeta,
            double[] omega) {
        return new MixedRepresentation(chains, Double.NaN, frameCount, rows, zeta, omega);
    }

    public AncestorChains chains() {
        return chains;
    }

    public Skeleton skeleton() {
        return chains.skeleton();
    }

    public int frameCount() {
        return frameCount;
    }

    /** The motion's frame time; NaN for a representation read from CSV (which does not hold it). */
    public double frameTimeSeconds() {
        return frameTimeSeconds;
    }

    /** ζ_v of frame t in radians, [0, π]; NaN for v in R. */
    public double zeta(int t, int v) {
        return zeta[t * skeleton().vertexCount() + v];
    }

    /** ω_v of frame t in radians, [0, 2π); NaN for v in R. */
    public double omega(int t, int v) {
        return omega[t * skeleton().vertexCount() + v];
    }

    /** Channel {@code k} of vertex v (in R) at frame t: radians for rotations, file units for positions. */
    public double channel(int t, int v, int k) {
        if (!chains.inR(v)) {
            throw new IllegalArgumentException(skeleton().name(v) + " is not in R: it has no Euler angles in ρ′");
        }
        Skeleton s = skeleton();
        return rows[t * s.channelCount() + s.channelStart(v) + k];
    }

    /** The world positions of every frame rebuilt from ρ′ alone, {@code frames × vertices × 3}. */
    public double[] positions() {
        Skeleton s = skeleton();
        int n = s.vertexCount();
        int c = s.channelCount();
        double[] out = new double[frameCount * 3 * n];
        double[] row = new double[c];
        double[] x = new double[3 * n];
        PositionRebuilder rebuilder = new PositionRebuilder(chains);
        for (int t = 0; t < frameCount; t++) {
            System.arraycopy(rows, t * c, row, 0, c);
            rebuilder.rebuild(row, zeta, omega, t * n, x);
            System.arraycopy(x, 0, out, t * 3 * n, 3 * n);
        }
        return out;
    }
}
