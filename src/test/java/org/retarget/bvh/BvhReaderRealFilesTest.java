package org.retarget.bvh;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.retarget.skeleton.Skeleton;

/**
 * Every file under {@code cmu/} and {@code other/} reads, and what it holds agrees with the
 * independent figures of {@code MANIFEST.tsv}: joint and End Site counts, rows, frame time.
 */
class BvhReaderRealFilesTest {
    private static Map<String, Map<String, String>> manifest;

    @BeforeAll
    static void loadManifest() {
        // absent data: each case skips itself (an assumption here would hide them all)
        manifest = Files.isDirectory(SharedBvhData.ROOT) ? SharedBvhData.manifest() : Map.of();
    }

    static Stream<Path> realFiles() {
        return SharedBvhData.parameters("cmu", "other");
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("realFiles")
    void readsAndMatchesTheManifest(Path file) {
        SharedBvhData.assumePresent();
        BvhFile read = BvhReader.read(file);
        Map<String, String> row = manifest.get(SharedBvhData.relative(file));
        assertTrue(row != null, "MANIFEST.tsv lists " + file);
        Skeleton s = read.motion().skeleton();
        int endSites = 0;
        for (int v = 0; v < s.vertexCount(); v++) {
            if (s.isEndSite(v)) {
                endSites++;
            }
        }
        assertEquals(Integer.parseInt(row.get("joints")), s.vertexCount() - endSites, "joints");
        assertEquals(Integer.parseInt(row.get("end_sites")), endSites, "End Sites");
        String[] frames = row.get("frames_declared/rows").split("/");
        assertEquals(Integer.parseInt(frames[1]), read.motion().frameCount(), "rows");
        assertEquals(Double.parseDouble(row.get("frame_time")), read.motion().frameTimeSeconds(), "frame time");
        List<String> warnings = read.warnings();
        if (!frames[0].equals(frames[1])) {
            assertTrue(warnings.stream().anyMatch(w -> w.contains("(Frames: " + frames[0] + ")")), warnings::toString);
        }
        for (int k = 0; k < read.motion().frameCount() * s.channelCount(); k++) {
            double value = read.motion().value(k / Math.max(1, s.channelCount()), k % s.channelCount());
            assertTrue(Double.isFinite(value));
        }
    }
}
