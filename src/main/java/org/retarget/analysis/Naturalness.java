package org.retarget.analysis;

import java.util.ArrayList;
import java.util.List;
import java.util.function.ToDoubleFunction;
import org.retarget.represent.AncestorChains;
import org.retarget.represent.AngleExtractor;
import org.retarget.represent.BoneLengths;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * How natural a motion's postures are by a database's standards: per joint, the share of its
 * frames whose (ζ, ω) fall in bins the database never visits, or visits rarely. The paper's future
 * work (Section V: "simple constraints can potentially be introduced on the vector and torsion
 * angles to constrain the characters to take only natural postures") turned into a figure, so that
 * a dgp result can be compared with a transfer result.
 *
 * <p>"Rare" is a density level set: a non-empty bin is rare when it is among the least-visited
 * bins that, taken whole count level by count level, hold at most {@code rareMass} of the
 * database's samples for that joint ({@link AngleHistogram#rareThreshold}). With rareMass = 0 only
 * never-visited bins count. A motion checked against a database made from all its own frames
 * therefore has no never-visited frames and at most rareMass rare ones.
 */
public final class Naturalness {

    /**
     * One joint's figures.
     *
     * @param joint      the joint (vertex) name
     * @param frames     frames checked (0 when the database does not know the joint)
     * @param never      frames in bins the database never visits
     * @param rare       frames in visited but rare bins
     * @param inDatabase whether the database has the joint
     * @param threshold  the count at or below which a visited bin is rare
     */
    public record Joint(String joint, long frames, long never, long rare, boolean inDatabase, int threshold) {
        /** Share of frames in never-visited bins, in [0, 1]; NaN without frames. */
        public double neverShare() {
            return frames == 0 ? Double.NaN : (double) never / frames;
        }

        /** Share of frames in rare bins (visited), in [0, 1]. */
        public double rareShare() {
            return frames == 0 ? Double.NaN : (double) rare / frames;
        }

        /** Share of frames in never-visited or rare bins. */
        public double unnaturalShare() {
            return frames == 0 ? Double.NaN : (double) (never + rare) / frames;
        }
    }

    /**
     * The whole motion's figures.
     *
     * @param joints        per joint, in vertex order
     * @param frames        frames of the motion
     * @param framesAnyNever frames in which at least one known joint is in a never-visited bin
     */
    public record Report(List<Joint> joints, long frames, long framesAnyNever) {
        public Report {
            joints = List.copyOf(joints);
        }

        /** Mean of the joints' unnatural shares (joints known to the database); NaN without any. */
        public double meanUnnaturalShare() {
            return mean(Joint::unnaturalShare);
        }

        /** Mean of the joints' never-visited shares (joints known to the database); NaN without any. */
        public double meanNeverShare() {
            return mean(Joint::neverShare);
        }

        private double mean(ToDoubleFunction<Joint> share) {
            return joints.stream().filter(j -> j.frames() > 0).mapToDouble(share).average().orElse(Double.NaN);
        }
    }

    private Naturalness() {
    }

    /** Checks every frame of {@code motion} against {@code database} on its own bins. */
    public static Report check(Motion motion, AngleDatabase database, double rareMass) {
        return check(motion, database, rareMass, 1);
    }

    /**
     * Checks every frame of {@code motion} against {@code database} on bins {@code coarsen} times
     * larger than the database's (a sparse database visits few of its small bins).
     */
    public static Report check(Motion motion, AngleDatabase database, double rareMass, int coarsen) {
        Skeleton s = motion.skeleton();
        AncestorChains chains = AncestorChains.of(s, BoneLengths.of(motion).lengths(), database.options().rule());
        AngleExtractor extractor = new AngleExtractor(chains);
        int n = s.vertexCount();
        AngleHistogram[] hist = new AngleHistogram[n];
        int[] threshold = new int[n];
        long[] never = new long[n];
        long[] rare = new long[n];
        boolean[] checked = new boolean[n];
        for (int v = 0; v < n; v++) {
            if (chains.anglesDefined(v)) {
                checked[v] = true;
                int vertex = v;
                database.joint(database.options().grouping().key(s.name(v))).ifPresent(j -> {
                    hist[vertex] = j.histogram().coarsened(coarsen);
                    threshold[vertex] = hist[vertex].rareThreshold(rareMass);
                });
            }
        }
        double bin = database.options().binDegrees() * coarsen;
        int rows = AngleHistogram.rowsFor(bin);
        double[] row = new double[s.channelCount()];
        double[] zeta = new double[n];
        double[] omega = new double[n];
        long anyNever = 0;
        for (int t = 0; t < motion.frameCount(); t++) {
            extractor.extract(motion.copyFrame(t, row), zeta, omega, 0);
            boolean frameNever = false;
            for (int v = 0; v < n; v++) {
                if (hist[v] == null) {
                    continue;
                }
                int count = hist[v].count(AngleHistogram.binOf(rows, bin, zeta[v], omega[v]));
                if (count == 0) {
                    never[v]++;
                    frameNever = true;
                } else if (count <= threshold[v]) {
                    rare[v]++;
                }
            }
            if (frameNever) {
                anyNever++;
            }
        }
        List<Joint> joints = new ArrayList<>();
        for (int v = 0; v < n; v++) {
            if (checked[v]) {
                boolean known = hist[v] != null;
                joints.add(new Joint(s.name(v), known ? motion.frameCount() : 0, never[v], rare[v], known,
                        threshold[v]));
            }
        }
        return new Report(joints, motion.frameCount(), anyNever);
    }
}
