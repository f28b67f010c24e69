package org.retarget.represent;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import org.junit.jupiter.api.Assumptions;
import org.retarget.bvh.BvhReader;
import org.retarget.skeleton.Motion;

/** Access to the shared real BVH files; tests skip with a message when the folder is absent. */
public final class SharedFiles {
    public static final Path DATA = Path.of("../shared/data/bvh");

    private SharedFiles() {
    }

    /** Every .bvh under the given sub-folders of the data folder, sorted; skips the test if absent. */
    public static List<Path> under(String... folders) {
        Assumptions.assumeTrue(Files.isDirectory(DATA), "shared test data not found: " + DATA.toAbsolutePath());
        try {
            List<Path> all = new java.util.ArrayList<>();
            for (String f : folders) {
                try (Stream<Path> s = Files.walk(DATA.resolve(f))) {
                    all.addAll(s.filter(p -> p.toString().endsWith(".bvh")).collect(Collectors.toList()));
                }
            }
            all.sort(null);
            return all;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** One shared file; skips the test if absent. */
    public static Motion read(String relative) {
        Path p = DATA.resolve(relative);
        Assumptions.assumeTrue(Files.isRegularFile(p), "shared test data not found: " + p.toAbsolutePath());
        return BvhReader.read(p).motion();
    }
}
