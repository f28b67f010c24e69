package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.OptionalDouble;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class BatchLogTest {
    @TempDir
    Path dir;

    private void run(String settings, String... outputs) throws IOException {
        try (BatchLog log = BatchLog.open(dir, settings)) {
            for (String o : outputs) {
                log.record(dir.resolve(o), new BatchRunner.Outcome(10, OptionalDouble.of(0.01), OptionalDouble.empty()), 1.5);
            }
        }
    }

    private List<String> lines() throws IOException {
        return Files.readAllLines(dir.resolve(BatchLog.FILE_NAME), StandardCharsets.UTF_8);
    }

    @Test
    void reRunsKeepOneLinePerFileTheLatest() throws IOException {
        run("--scale shoulders=0.7", "a.bvh", "sub/b.bvh");
        run("--scale shoulders=0.8", "a.bvh");
        assertEquals(3, lines().size(), "appended while running");
        BatchLog reopened = BatchLog.open(dir, "x");
        assertEquals(2, lines().size(), "opening compacts");
        assertEquals("--scale shoulders=0.8", reopened.latest(dir.resolve("a.bvh")).settings());
        assertEquals("--scale shoulders=0.7", reopened.latest(dir.resolve("sub/b.bvh")).settings());
        assertEquals(10, reopened.latest(dir.resolve("sub/b.bvh")).frames());
        assertEquals(List.of("sub/b.bvh", "a.bvh"), lines().stream()
                .map(l -> l.replaceAll(".*\"output\":\"([^\"]*)\".*", "$1")).toList(), "latest order");
    }

    @Test
    void aLineCutShortIsDroppedAndACleanLogIsNotRewritten() throws IOException {
        run("s", "a.bvh");
        Path file = dir.resolve(BatchLog.FILE_NAME);
        String clean = Files.readString(file);
        Files.writeString(file, clean + "{\"output\":\"b.bv");
        BatchLog.open(dir, "s");
        assertEquals(clean, Files.readString(file));
        assertNull(BatchLog.open(dir, "s").latest(dir.resolve("b.bvh")));
        long modified = Files.getLastModifiedTime(file).toMillis();
        Files.setLastModifiedTime(file, java.nio.file.attribute.FileTime.fromMillis(modified - 10_000));
        BatchLog.open(dir, "s");
        assertEquals(modified - 10_000, Files.getLastModifiedTime(file).toMillis(), "nothing to drop: untouched");
    }
}
