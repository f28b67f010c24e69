package org.retarget.bvh;

import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;
import org.retarget.skeleton.Motion;

/**
 * The shared real BVH files under {@code ../shared/data/bvh} (relative to the project root), for
 * tests. Every accessor skips the calling test, with a message, when the folder is absent.
 */
public final class SharedBvhData {
    /** The root of the shared BVH folder. */
    public static final Path ROOT = Path.of("../shared/data/bvh");

    private SharedBvhData() {
    }

    /** Skips the calling test when the shared data is not there. */
    public static void assumePresent() {
        assumeTrue(Files.isDirectory(ROOT), "shared BVH data not found at " + ROOT.toAbsolutePath()
                + " (tests on real files are skipped)");
    }

    /** Every {@code .bvh} file under the given folders of the shared data (recursively), sorted. */
    public static List<Path> files(String... folders) {
        assumePresent();
        List<Path> result = new ArrayList<>();
        for (String folder : folders) {
            try (Stream<Path> s = Files.walk(ROOT.resolve(folder))) {
                s.filter(p -> Files.isRegularFile(p) && p.getFileName().toString().endsWith(".bvh"))
                        .sorted().forEach(result::add);
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }
        return result;
    }

    /**
     * The arguments of a test parameterised over {@link #files}: those files, or, when the shared
     * data is absent, the one absent {@link #ROOT}, so that the test runs once and is reported as
     * skipped with the reason (an assumption in the argument factory would drop every case
     * uncounted). Such a test starts with {@link #assumePresent()}.
     */
    public static Stream<Path> parameters(String... folders) {
        return Files.isDirectory(ROOT) ? files(folders).stream() : Stream.of(ROOT);
    }

    /**
     * One file (or folder) of the shared data, e.g. {@code file("edge/tiny/x.bvh")}: skips the test
     * when the shared data is absent, fails it when the data is there without that file.
     */
    public static Path file(String relative) {
        assumePresent();
        Path p = ROOT.resolve(relative);
        if (!Files.exists(p)) {
            throw new AssertionError("shared BVH file not found: " + p.toAbsolutePath()
                    + " (the shared data is there without it)");
        }
        return p;
    }

    /** The motion of one file of the shared data ({@link #file}), e.g. {@code motion("cmu/05_20.bvh")}. */
    public static Motion motion(String relative) {
        return BvhReader.read(file(relative)).motion();
    }

    /** The path of {@code file} relative to {@link #ROOT}, with {@code /}, as MANIFEST.tsv names it. */
    public static String relative(Path file) {
        return ROOT.relativize(file).toString().replace('\\', '/');
    }

    /** The rows of {@code ../shared/data/MANIFEST.tsv}, by file (relative to ROOT), column name to value. */
    public static Map<String, Map<String, String>> manifest() {
        assumePresent();
        Path tsv = ROOT.resolveSibling("MANIFEST.tsv");
        try {
            List<String> lines = Files.readAllLines(tsv);
            String[] header = lines.get(0).split("\t", -1);
            Map<String, Map<String, String>> rows = new HashMap<>();
            for (String line : lines.subList(1, lines.size())) {
                if (line.isBlank()) {
                    continue;
                }
                String[] cells = line.split("\t", -1);
                Map<String, String> row = new HashMap<>();
                for (int i = 0; i < header.length && i < cells.length; i++) {
                    row.put(header[i], cells[i]);
                }
                rows.put(cells[0], row);
            }
            return rows;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
