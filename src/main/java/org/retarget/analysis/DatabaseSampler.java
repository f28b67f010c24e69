package org.retarget.analysis;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.SplittableRandom;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import org.retarget.bvh.BvhFormatException;
import org.retarget.bvh.BvhReader;
import org.retarget.represent.AncestorChains;
import org.retarget.represent.AngleExtractor;
import org.retarget.represent.BoneLengths;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * Draws the random sample of Section V: every frame of every file is taken with probability
 * {@code fraction}, independently per repeat, and (ζ, ω) of every vertex whose angles are defined
 * (not in R, bone of non-zero length) is counted in the histogram of its group; files of different
 * skeletons pool by joint name ({@link JointGrouping}). A skeleton with two vertices of one group
 * counts both. The draw of file f in repeat r is seeded from (seed, r, f's path
 * relative to the input it was found under), so it does not depend on the order of the files.
 */
public final class DatabaseSampler {

    /** Hears about each file. */
    public interface Listener {
        /** A file was read and sampled. */
        default void read(Path file, long bytes) {
        }

        /** A file could not be read; it is skipped. */
        default void failed(Path file, String message) {
        }
    }

    /** A file found under an input, with the key that seeds its draw. */
    public record Input(Path file, String key) {
    }

    private final SamplingOptions options;

    private DatabaseSampler(SamplingOptions options) {
        this.options = options;
    }

    public static DatabaseSampler with(SamplingOptions options) {
        return new DatabaseSampler(options);
    }

    /**
     * Every {@code .bvh} file (any case) under the given files and folders, folders searched
     * recursively, each folder's files sorted by path; a file given directly is taken whatever its
     * extension.
     */
    public static List<Input> bvhFilesUnder(List<Path> inputs) throws IOException {
        List<Input> out = new ArrayList<>();
        for (Path in : inputs) {
            if (Files.isDirectory(in)) {
                try (Stream<Path> s = Files.walk(in)) {
                    List<Path> found = s.filter(p -> Files.isRegularFile(p)
                            && p.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".bvh"))
                            .sorted().collect(Collectors.toList());
                    for (Path p : found) {
                        out.add(new Input(p, in.relativize(p).toString().replace('\\', '/')));
                    }
                } catch (UncheckedIOException e) {
                    throw e.getCause();
                }
            } else if (Files.isRegularFile(in)) {
                out.add(new Input(in, in.getFileName().toString()));
            } else {
                throw new IOException(in + ": no such file or folder");
            }
        }
        return out;
    }

    /** Samples the files; unreadable ones are reported to the listener and skipped. */
    public AngleDatabase sample(List<Input> inputs, Listener listener) {
        int repeats = options.repeats();
        int rows = AngleHistogram.rowsFor(options.binDegrees());
        Map<String, Group> groups = new LinkedHashMap<>();
        long[] sampled = new long[repeats];
        long frames = 0;
        int files = 0;
        SplittableRandom[] rng = new SplittableRandom[repeats];
        boolean[] drawn = new boolean[repeats];
        for (Input input : inputs) {
            Motion motion;
            long bytes;
            try {
                bytes = Files.size(input.file());
                motion = BvhReader.read(input.file()).motion();
            } catch (BvhFormatException e) {
                listener.failed(input.file(), e.getMessage());
                continue;
            } catch (IOException e) {
                listener.failed(input.file(), input.file() + ": " + e.getMessage());
                continue;
            } catch (UncheckedIOException e) {
                listener.failed(input.file(), input.file() + ": " + e.getCause().getMessage());
                continue;
            } catch (RuntimeException e) {
                listener.failed(input.file(), input.file() + ": could not be read: " + e);
                continue;
            }
            files++;
            frames += motion.frameCount();
            Skeleton s = motion.skeleton();
            AncestorChains chains = AncestorChains.of(s, BoneLengths.of(motion).lengths(), options.rule());
            AngleExtractor extractor = new AngleExtractor(chains);
            int n = s.vertexCount();
            Group[] byVertex = new Group[n];
            for (int v = 0; v < n; v++) {
                if (chains.anglesDefined(v)) {
                    Group g = groups.computeIfAbsent(options.grouping().key(s.name(v)),
                            name -> new Group(name, repeats));
                    g.files++;
                    g.angleVertices.merge(s.name(chains.ancestor(v, 1)), 1, Integer::sum);
                    byVertex[v] = g;
                }
            }
            for (int r = 0; r < repeats; r++) {
                rng[r] = new SplittableRandom(mix(options.seed(), r, input.key()));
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
            listener.read(input.file(), bytes);
        }
        Map<String, JointStatistics> joints = new LinkedHashMap<>();
        for (Group g : groups.values()) {
            joints.put(g.name, g.toStatistics(options.binDegrees()));
        }
        return new AngleDatabase(options, files, frames, sampled, joints);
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
