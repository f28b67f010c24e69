package org.retarget.pipeline;

import java.io.IOException;
import java.nio.file.FileSystemLoopException;
import java.nio.file.FileVisitOption;
import java.nio.file.FileVisitResult;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.SimpleFileVisitor;
import java.nio.file.attribute.BasicFileAttributes;
import java.util.ArrayList;
import java.util.EnumSet;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;

/**
 * The BVH files of a library given as files and folders: what {@code retarget stats} samples and
 * what a batch ({@link BatchRunner#plan}) retargets.
 */
public final class BvhLibrary {

    /**
     * A file and its path relative to the folder it was found under, or its name for a file given
     * directly. The relative path is a {@link Path} made from the listing, so its bytes are the file
     * system's even where they are not text in the locale's encoding (a 0xFF byte under UTF-8).
     */
    public record Entry(Path file, Path relative) {
        /** The relative path as '/'-separated text (for display and keys; lossy for non-text names). */
        public String key() {
            return relative.toString().replace('\\', '/');
        }
    }

    private BvhLibrary() {
    }

    /**
     * Every {@code .bvh} file (any case) under the given files and folders, folders searched
     * recursively (through symbolic links), each folder's files sorted by path; a file given directly is taken whatever its
     * extension, keyed by its name. A file reached twice (overlapping inputs such as {@code lib} and
     * {@code lib/sub}, or one named twice) is listed once, as first reached, so that nothing is
     * counted or retargeted twice; a file linked under another name is another entry (its own output). A missing input is a {@link NoSuchFileException}
     * ({@code "X: no such file or folder"}).
     */
    public static List<Entry> under(List<Path> inputs) throws IOException {
        List<Entry> out = new ArrayList<>();
        Set<Path> seen = new HashSet<>();
        for (Path in : inputs) {
            if (Files.isDirectory(in)) {
                for (Path p : filesUnder(in)) {
                    if (seen.add(p.toAbsolutePath().normalize())) {
                        out.add(new Entry(p, in.relativize(p)));
                    }
                }
            } else if (Files.isRegularFile(in)) {
                if (seen.add(in.toAbsolutePath().normalize())) {
                    out.add(new Entry(in, in.getFileName()));
                }
            } else {
                throw new NoSuchFileException(in.toString(), null, "no such file or folder");
            }
        }
        return out;
    }

    /**
     * The {@code .bvh} files below {@code folder}, sorted, following symbolic links to folders and
     * files (a link that leads back into a folder being walked is not followed again).
     */
    private static List<Path> filesUnder(Path folder) throws IOException {
        List<Path> found = new ArrayList<>();
        Files.walkFileTree(folder, EnumSet.of(FileVisitOption.FOLLOW_LINKS), Integer.MAX_VALUE,
                new SimpleFileVisitor<>() {
                    @Override
                    public FileVisitResult visitFile(Path file, BasicFileAttributes attributes) {
                        if (attributes.isRegularFile()
                                && file.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".bvh")) {
                            found.add(file);
                        }
                        return FileVisitResult.CONTINUE;
                    }

                    @Override
                    public FileVisitResult visitFileFailed(Path file, IOException e) throws IOException {
                        if (e instanceof FileSystemLoopException || Files.isSymbolicLink(file)) {
                            return FileVisitResult.CONTINUE; // a loop, or a dangling link: nothing to read
                        }
                        throw e;
                    }
                });
        found.sort(null);
        return found;
    }
}
