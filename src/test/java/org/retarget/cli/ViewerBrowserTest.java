package org.retarget.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.SharedBvhData;

/**
 * The viewer page in a real browser (headless Chromium): its check-mode positions are the project's
 * forward kinematics on real files, and it logs no console message. Skipped, saying why, where no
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
}
