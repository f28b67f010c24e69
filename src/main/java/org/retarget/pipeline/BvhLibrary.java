package org.retarget.pipeline;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.Locale;
import java.util.stream.Collectors;
import java.util.stream.Stream;

/**
 * The BVH files of a library given as files and folders: what {@code retarget stats} samples and
 * what a batch ({@link BatchRunner#plan}) retargets.
 */
public final class BvhLibrary {

    /**
     * A file and its key: its path relative to the folder it was found under ('/' separated), or its
     * name for a file given directly.
     */
    public record Entry(Path file, String key) {
    }

    private BvhLibrary() {
    }

    /**
     * Every {@code .bvh} file (any case) under the given files and folders, folders searched
     * recursively, each folder's files sorted by path; a file given directly is taken whatever its
     * extension, keyed by its name. A file reached twice (overlapping inputs such as {@code lib} and
     * {@code lib/sub}, or one named twice) is listed once, as first reached, so that nothing is
     * counted or retargeted twice. A missing input is a {@link NoSuchFileException}
     * ({@code "X: no such file or folder"}).
     */
    public static List<Entry> under(List<Path> inputs) throws IOException {
        List<Entry> out = new ArrayList<>();
        Set<Path> seen = new HashSet<>();
        for (Path in : inputs) {
            if (Files.isDirectory(in)) {
                try (Stream<Path> s = Files.walk(in)) {
                    List<Path> found = s.filter(p -> Files.isRegularFile(p)
                            && p.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".bvh"))
                            .sorted().collect(Collectors.toList());
                    for (Path p : found) {
                        if (seen.add(p.toAbsolutePath().normalize())) {
                            out.add(new Entry(p, in.relativize(p).toString().replace('\\', '/')));
                        }
                    }
                } catch (UncheckedIOException e) {
                    throw e.getCause();
                }
            } else if (Files.isRegularFile(in)) {
                if (seen.add(in.toAbsolutePath().normalize())) {
                    out.add(new Entry(in, in.getFileName().toString()));
                }
            } else {
                throw new NoSuchFileException(in.toString(), null, "no such file or folder");
            }
        }
        return out;
    }
}
