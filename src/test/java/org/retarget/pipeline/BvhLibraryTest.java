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
        assertEquals(List.of(new BvhLibrary.Entry(dir.resolve("lib/a.bvh"), "a.bvh"),
                new BvhLibrary.Entry(lib.resolve("b.BVH"), "sub/b.BVH"),
                new BvhLibrary.Entry(single, "clip.motion")), found);
    }

    @Test
    void aFileReachedTwiceIsListedOnce() throws IOException {
        Path sub = Files.createDirectories(dir.resolve("lib/sub"));
        Path clip = Files.writeString(sub.resolve("c.bvh"), "x");
        List<BvhLibrary.Entry> found = BvhLibrary.under(List.of(dir.resolve("lib"), sub, clip));
        assertEquals(List.of(new BvhLibrary.Entry(clip, "sub/c.bvh")), found);
        assertEquals(1, BatchRunner.plan(List.of(dir.resolve("lib"), sub), dir.resolve("out")).size());
    }

    @Test
    void aMissingInputIsNamed() {
        Path missing = dir.resolve("nothing");
        NoSuchFileException e = assertThrows(NoSuchFileException.class, () -> BvhLibrary.under(List.of(missing)));
        assertEquals(missing + ": no such file or folder", e.getMessage());
    }
}
