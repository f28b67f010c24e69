package org.retarget.analysis;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;
import org.retarget.represent.AncestorChains;
import org.retarget.represent.AngleExtractor;
import org.retarget.represent.BoneLengths;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * Draws the random sample of Section V, one motion at a time: every frame is taken with
 * probability {@code fraction}, independently per repeat, and (ζ, ω) of every vertex whose angles
 * are defined (not in R, bone of non-zero length) is counted in the histogram of its group; motions
 * of different skeletons pool by joint name ({@link JointGrouping}); a skeleton with two vertices of
 * one group counts both. The draw of a motion in repeat r is seeded from (seed, r, the motion's
 * key, e.g. its path relative to the library), so it does not depend on the order of the motions.
 * Memory grows with the samples (an int per sampled angle pair), not with the motions.
 *
 * <p>Reading files is the caller's business (this package does not parse BVH); see
 * {@code retarget stats}. Not thread-safe.
 */
public final class DatabaseSampler {
    private final SamplingOptions options;
    private final int rows;
    private final Map<String, Group> groups = new LinkedHashMap<>();
    private final long[] sampled;
    private final SplittableRandom[] rng;
    private final boolean[] drawn;
    private long frames;
    private int motions;

    private DatabaseSampler(SamplingOptions options) {
        this.options = options;
        this.rows = AngleHistogram.rowsFor(options.binDegrees());
        this.sampled = new long[options.repeats()];
        this.rng = new SplittableRandom[options.repeats()];
        this.drawn = new boolean[options.repeats()];
    }

    /** An empty sampler. */
    public static DatabaseSampler with(SamplingOptions options) {
        return new DatabaseSampler(options);
    }

    /** Samples the frames of {@code motion}; {@code key} seeds its draw (e.g. its relative path). */
    public DatabaseSampler add(String key, Motion motion) {
        int repeats = options.repeats();
        motions++;
        frames += motion.frameCount();
        Skeleton s = motion.skeleton();
        AncestorChains chains = AncestorChains.of(s, BoneLengths.of(motion).lengths(), options.rule());
        AngleExtractor extractor = new AngleExtractor(chains);
        int n = s.vertexCount();
        Group[] byVertex = new Group[n];
        for (int v = 0; v < n; v++) {
            if (chains.anglesDefined(v)) {
                Group g = groups.computeIfAbsent(options.grouping().key(s.name(v)), name -> new Group(name, repeats));
                g.files++;
                g.angleVertices.merge(s.name(chains.ancestor(v, 1)), 1, Integer::sum);
                byVertex[v] = g;
            }
        }
        for (int r = 0; r < repeats; r++) {
            rng[r] = new SplittableRandom(mix(options.seed(), r, key));
        }
        double[] row = new double[s.channelCount()];
        double[] zeta = new double[n];
        double[] omega = new double[n];
        for (int t = 0; t < motion.frameCount(); t++) {
            boolean any = false;
            for (int r = 0; r < repeats; r++) {
                drawn[r] = rng[r].nextDouble() < options.fraction();
                any |= drawn[r];
            }
            if (!any) {
                continue;
            }
            extractor.extract(motion.copyFrame(t, row), zeta, omega, 0);
            for (int r = 0; r < repeats; r++) {
                if (!drawn[r]) {
                    continue;
                }
                sampled[r]++;
                for (int v = 0; v < n; v++) {
                    if (byVertex[v] != null) {
                        byVertex[v].add(r, AngleHistogram.binOf(rows, options.binDegrees(), zeta[v], omega[v]));
                    }
                }
            }
        }
        return this;
    }

    /** The statistics of everything added so far. */
    public AngleDatabase database() {
        Map<String, JointStatistics> joints = new LinkedHashMap<>();
        for (Group g : groups.values()) {
            joints.put(g.name, g.toStatistics(options.binDegrees()));
        }
        return new AngleDatabase(options, motions, frames, sampled, joints);
    }

    /** A seed from the options' seed, the repeat and the file's key (SplitMix64 finaliser). */
    static long mix(long seed, int repeat, String key) {
        long h = seed * 0x9E3779B97F4A7C15L + repeat * 0xBF58476D1CE4E5B9L + key.hashCode() * 0x94D049BB133111EBL;
        h = (h ^ (h >>> 30)) * 0xBF58476D1CE4E5B9L;
        h = (h ^ (h >>> 27)) * 0x94D049BB133111EBL;
        return h ^ (h >>> 31);
    }

    /** Samples of one joint name, as growing lists of bin indices per repeat. */
    private static final class Group {
        final String name;
        final int[][] bins;
        final int[] sizes;
        final Map<String, Integer> angleVertices = new HashMap<>();
        int files;

        Group(String name, int repeats) {
            this.name = name;
            this.bins = new int[repeats][16];
            this.sizes = new int[repeats];
        }

        void add(int repeat, int bin) {
            if (sizes[repeat] == bins[repeat].length) {
                bins[repeat] = java.util.Arrays.copyOf(bins[repeat], 2 * sizes[repeat]);
            }
            bins[repeat][sizes[repeat]++] = bin;
        }

        JointStatistics toStatistics(double binDegrees) {
            List<AngleHistogram> h = new ArrayList<>();
            for (int r = 0; r < bins.length; r++) {
                h.add(AngleHistogram.ofBins(binDegrees, bins[r], sizes[r]));
            }
            String vertex = angleVertices.entrySet().stream()
                    .max(Map.Entry.<String, Integer>comparingByValue().thenComparing(Map.Entry.comparingByKey(
                            java.util.Comparator.reverseOrder())))
                    .map(Map.Entry::getKey).orElse("");
            return new JointStatistics(name, vertex, files, h);
        }
    }
}
