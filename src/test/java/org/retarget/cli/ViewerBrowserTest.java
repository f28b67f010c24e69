package org.retarget.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.SharedBvhData;

/**
 * The viewer page in a real browser (headless Chromium): its check-mode positions are the project's
 * forward kinematics on real files, it logs no console message, and its controls (keys, slider, speed,
 * play/pause) move the frame as they should. Skipped, saying why, where no
 * Chromium is installed; {@code scripts/check-viewer} runs the same check on more frames and files.
 */
class ViewerBrowserTest {
    @TempDir
    Path dir;

    private static Path chromium() {
        return ViewerCheck.findChromium().orElseGet(() -> {
            assumeTrue(false, "no headless Chromium on the PATH nor in $CHROMIUM (Debian: apt-get install chromium):"
                    + " the browser check of the viewer page is skipped");
            return null;
        });
    }

    private Path view(String name, Path... inputs) {
        Path page = dir.resolve(name);
        String[] args = new String[inputs.length + 4];
        args[0] = "view";
        for (int i = 0; i < inputs.length; i++) {
            args[i + 1] = inputs[i].toString();
        }
        args[inputs.length + 1] = "-q";
        args[inputs.length + 2] = "-o";
        args[inputs.length + 3] = page.toString();
        CommandRun run = CommandRun.of(args);
        assertEquals(0, run.exitCode(), run.err());
        return page;
    }

    private static void assertOk(ViewerCheck.Result r) {
        assertTrue(r.ok(), () -> "frame " + r.frame() + ": " + r.problems());
        assertTrue(r.joints() > 0);
    }

    @Test
    void aCmuClipBesideItsRetargetOntoAnotherRigShowsTheProjectsPositions() throws Exception {
        Path browser = chromium();
        Path cmu = SharedBvhData.file("cmu/13_26_gzcommon.bvh");
        Path cross = dir.resolve("13_26_on_lafan1.bvh");
        CommandRun retarget = CommandRun.of(cmu.toString(), "--target-skeleton",
                SharedBvhData.file("other/lafan1/bvhio_file1_lafan1.bvh").toString(), "-q", "-o", cross.toString());
        assertEquals(0, retarget.exitCode(), retarget.err());
        Path page = view("cross.html", cmu, cross);
        ViewerCheck.Result r = ViewerCheck.check(browser, page, List.of(cmu, cross), 1500);
        assertOk(r);
        int vertices = BvhReader.read(cmu).motion().skeleton().vertexCount()
                + BvhReader.read(cross).motion().skeleton().vertexCount();
        assertEquals(vertices, r.joints(), "every joint and End Site of both rigs");
    }

    @Test
    void aFileWithPositionChannelsOnEveryJointShowsTheProjectsPositions() throws Exception {
        Path browser = chromium();
        Path sixChannels = SharedBvhData.file("other/lo-th/avatarlab_walk_daz6ch.bvh");
        assertOk(ViewerCheck.check(browser, view("six.html", sixChannels), List.of(sixChannels), 20));
    }

    @Test
    void aNameThatRepeatsStandsForItsFirstVertex() throws Exception {
        Path browser = chromium();
        // 66 joints, 13 of them named Site (the reader warns and keeps them)
        Path sites = SharedBvhData.file("edge/malformed/alinen_tpose_JOINT_root_and_JOINT_Site_CHANNELS0.bvh");
        ViewerCheck.Result r = ViewerCheck.check(browser, view("sites.html", sites), List.of(sites), 0);
        assertOk(r);
        assertEquals(66 - 12, r.joints());
    }

    @Test
    void theCheckSeesAnotherMotionAndABadFrame() throws Exception {
        Path browser = chromium();
        Path walk = SharedBvhData.file("other/lo-th/avatarlab_walk_daz6ch.bvh");
        Path idle = SharedBvhData.file("other/lo-th/avatarlab_idle1_daz6ch.bvh");
        Path page = view("walk.html", walk);
        ViewerCheck.Result other = ViewerCheck.check(browser, page, List.of(idle), 10);
        assertFalse(other.ok());
        assertTrue(other.maxDifference() > 1, "the same rig in another motion: " + other.maxDifference());
        ViewerCheck.Dump bad = ViewerCheck.open(browser, page, "check=36");
        assertEquals("", bad.positions());
        assertTrue(bad.errors().stream().anyMatch(e -> e.contains("check=36: expected a frame number from 0 to 35")),
                bad.errors().toString());
    }

    @Test
    void theControlsStepPlayAndPauseAsAUserDrivesThem() throws Exception {
        Path browser = chromium();
        Path page = view("demo.html", Path.of(RenderCommandTest.DEMO));
        Path harness = dir.resolve("harness.html");
        String html = new String(ViewerBrowserTest.class.getResourceAsStream("viewer-ui-harness.html").readAllBytes(),
                StandardCharsets.UTF_8);
        Files.writeString(harness, html.replace("PAGE?", page.getFileName() + "?"));
        ViewerCheck.Dump dump = ViewerCheck.open(browser, harness.toUri().toString(),
                "--allow-file-access-from-files", "--virtual-time-budget=5000");
        assertEquals(List.of(), dump.errors());
        JsonNode ui = new ObjectMapper().readTree(dump.ui());
        assertEquals(0, ui.get("errors").size(), ui.toString());
        Map<String, JsonNode> steps = new LinkedHashMap<>();
        ui.get("steps").forEach(s -> steps.put(s.get("step").asText(), s));
        assertEquals(10, steps.get("opened").get("frame").asInt(), "?frame=10");
        assertEquals("frame 10 / 600 \u00b7 0.083 s", steps.get("opened").get("clock").asText());
        assertEquals(12, steps.get("right right").get("frame").asInt());
        assertEquals(2, steps.get("shift left").get("frame").asInt(), "shift steps ten frames");
        assertEquals(300, steps.get("slider 300").get("frame").asInt());
        assertTrue(steps.get("slider 300").get("footer").asText().startsWith("frame 300 \u00b7 2.500 s"),
                steps.get("slider 300").toString());
        // 120 frames/s at 2x for 1 s: 240 frames on (give or take the milliseconds between the click and the step)
        int played = steps.get("play 1 s at 2x").get("frame").asInt();
        assertTrue(played >= 530 && played <= 550, "played to " + played);
        assertEquals("pause", steps.get("play 1 s at 2x").get("button").asText());
        assertEquals(played, steps.get("space, 2 s later").get("frame").asInt(), "space pauses");
        assertEquals("play", steps.get("space, 2 s later").get("button").asText());
        assertEquals(600, steps.get("end").get("frame").asInt());
        assertEquals(600, steps.get("right at the end").get("frame").asInt());
        assertEquals(0, steps.get("home").get("frame").asInt());
    }
}
