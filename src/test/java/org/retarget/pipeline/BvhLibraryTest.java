package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class BvhLibraryTest {
    @TempDir
    Path dir;

    @Test
    void foldersGiveTheirBvhFilesOfAnyCaseKeyedByRelativePathAndFilesTheirName() throws IOException {
        Path lib = Files.createDirectories(dir.resolve("lib/sub"));
        Files.writeString(lib.resolve("b.BVH"), "x");
        Files.writeString(dir.resolve("lib/a.bvh"), "x");
        Files.writeString(dir.resolve("lib/notes.txt"), "x");
        Path single = Files.writeString(dir.resolve("clip.motion"), "x");
        List<BvhLibrary.Entry> found = BvhLibrary.under(List.of(dir.resolve("lib"), single));
        assertEquals(List.of(new BvhLibrary.Entry(dir.resolve("lib/a.bvh"), Path.of("a.bvh")),
                new BvhLibrary.Entry(lib.resolve("b.BVH"), Path.of("sub/b.BVH")),
                new BvhLibrary.Entry(single, Path.of("clip.motion"))), found);
    }

    @Test
    void aFileReachedTwiceIsListedOnce() throws IOException {
        Path sub = Files.createDirectories(dir.resolve("lib/sub"));
        Path clip = Files.writeString(sub.resolve("c.bvh"), "x");
        List<BvhLibrary.Entry> found = BvhLibrary.under(List.of(dir.resolve("lib"), sub, clip));
        assertEquals(List.of(new BvhLibrary.Entry(clip, Path.of("sub/c.bvh"))), found);
        assertEquals(1, BatchRunner.plan(List.of(dir.resolve("lib"), sub), dir.resolve("out")).size());
    }

    @Test
    void aMissingInputIsNamed() {
        Path missing = dir.resolve("nothing");
        NoSuchFileException e = assertThrows(NoSuchFileException.class, () -> BvhLibrary.under(List.of(missing)));
        assertEquals(missing + ": no such file or folder", e.getMessage());
    }

    @Test
    void symbolicLinksToFoldersAreFollowedAndLoopsAreNot() throws IOException {
        Path real = Files.createDirectories(dir.resolve("real/sub"));
        Files.writeString(dir.resolve("real/a.bvh"), "x");
        Path elsewhere = Files.createDirectories(dir.resolve("elsewhere"));
        Files.writeString(elsewhere.resolve("b.bvh"), "x");
        Files.createSymbolicLink(real.resolve("linked"), elsewhere);
        Files.createSymbolicLink(real.resolve("loop"), dir.resolve("real"));
        Path link = Files.createSymbolicLink(dir.resolve("link"), dir.resolve("real"));
        List<BvhLibrary.Entry> found = BvhLibrary.under(List.of(link));
        assertEquals(List.of(new BvhLibrary.Entry(link.resolve("a.bvh"), Path.of("a.bvh")),
                new BvhLibrary.Entry(link.resolve("sub/linked/b.bvh"), Path.of("sub/linked/b.bvh"))), found);
    }

    @Test
    void aFileLinkedUnderAnotherNameIsAnEntryOfItsOwn() throws IOException {
        Path lib = Files.createDirectories(dir.resolve("lib/a"));
        Files.writeString(lib.resolve("x.bvh"), "x");
        Path b = Files.createDirectories(dir.resolve("lib/b"));
        Files.createSymbolicLink(b.resolve("x.bvh"), lib.resolve("x.bvh"));
        List<BvhLibrary.Entry> found = BvhLibrary.under(List.of(dir.resolve("lib"), dir.resolve("lib/a")));
        assertEquals(List.of(new BvhLibrary.Entry(dir.resolve("lib/a/x.bvh"), Path.of("a/x.bvh")),
                new BvhLibrary.Entry(dir.resolve("lib/b/x.bvh"), Path.of("b/x.bvh"))), found);
    }

    @Test
    void aNameThatIsNotUtf8KeepsItsBytesInTheOutputPath() throws Exception {
        Path lib = Files.createDirectories(dir.resolve("lib"));
        // the name a\xFFb.bvh: made by the shell, since a Java string cannot name it under UTF-8
        Process p = new ProcessBuilder("sh", "-c", "printf x > \"$(printf 'a\\377b.bvh')\"").directory(lib.toFile())
                .start();
        assertEquals(0, p.waitFor());
        Path input;
        try (var files = Files.list(lib)) {
            input = files.findFirst().orElseThrow();
        }
        assertEquals("a\uFFFDb.bvh", input.getFileName().toString()); // how the JVM shows the byte under UTF-8
        List<BatchRunner.Job> jobs = BatchRunner.plan(List.of(lib), dir.resolve("out"));
        assertEquals(1, jobs.size());
        // Path equality compares the file system's bytes: 0xFF, not U+FFFD's EF BF BD
        assertEquals(input.getFileName(), jobs.get(0).output().getFileName());
        Files.createDirectories(dir.resolve("out"));
        Files.writeString(jobs.get(0).output(), "y");
        try (var files = Files.list(dir.resolve("out"))) {
            assertEquals(List.of(input.getFileName()), files.map(Path::getFileName).toList());
        }
    }
}
