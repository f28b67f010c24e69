package org.retarget.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.retarget.analysis.plot.ViewerPages;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.SharedBvhData;
import org.retarget.pipeline.PlantedFeet;
import org.retarget.skeleton.Motion;

/** {@code retarget view}: the page it writes and its answers to bad input, as every command's. */
class ViewCommandTest {
    private static final String DEMO = RenderCommandTest.DEMO;

    @TempDir
    Path dir;

    private ViewerPages page(Path html) throws IOException {
        return ViewerPages.parse(Files.readString(html));
    }

    @Test
    void writesOnePageWithAPanelPerInputAndItsLabel() throws IOException {
        Path out = dir.resolve("sub/view.html");
        CommandRun run = CommandRun.of("view", DEMO, DEMO, "--labels", "original,copy", "-o", out.toString());
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(run.err().startsWith("retarget: wrote " + out + " (2 clips, 601 frames, "), run.err());
        JsonNode data = page(out).data();
        assertEquals("original", data.get("clips").get(0).get("label").asText());
        assertEquals("copy", data.get("clips").get(1).get("label").asText());
        assertEquals("demo_contact.bvh", data.get("clips").get(1).get("file").asText());
        assertFalse(data.get("overlay").asBoolean());
        assertEquals(1, data.get("up").asInt());
        try (Stream<Path> files = Files.list(out.getParent())) {
            assertEquals(List.of(out), files.toList(), "no temporary file left");
        }
        CommandRun overlay = CommandRun.of("view", DEMO, "--overlay", "--up-axis", "z", "-q", "-o", out.toString());
        assertEquals(new CommandRun(0, "", ""), overlay);
        assertTrue(page(out).data().get("overlay").asBoolean());
        assertEquals(2, page(out).data().get("up").asInt());
        assertEquals("demo_contact.bvh", page(out).data().get("clips").get(0).get("label").asText(), "the file name");
    }

    @Test
    void marksEachClipsPlantedFeet() throws IOException {
        Path out = dir.resolve("view.html");
        assertEquals(0, CommandRun.of("view", DEMO, "-o", out.toString()).exitCode());
        Motion m = BvhReader.read(Path.of(DEMO)).motion();
        PlantedFeet feet = PlantedFeet.of(m, 1);
        JsonNode json = page(out).data().get("clips").get(0).get("feet");
        assertEquals(feet.count(), json.size());
        int planted = 0;
        for (int i = 0; i < feet.count(); i++) {
            assertEquals(feet.vertex(i), json.get(i).get("vertex").asInt());
            JsonNode runs = json.get(i).get("runs");
            for (int t = 0; t < m.frameCount(); t++) {
                boolean inRun = false;
                for (int r = 0; r < runs.size(); r += 2) {
                    inRun |= runs.get(r).asInt() <= t && t <= runs.get(r + 1).asInt();
                }
                assertEquals(feet.weight(t, i) >= 0.5, inRun, "foot " + i + " frame " + t);
                planted += inRun ? 1 : 0;
            }
        }
        assertTrue(planted > m.frameCount(), "the demo stands: its feet are planted most of the time, " + planted);
    }

    @Test
    void mixedFrameRatesAreShownAtTheFirstClipsTimeAndSaidSo() throws IOException {
        Path cmu = SharedBvhData.file("cmu/13_26_gzcommon.bvh");
        Path lafan = SharedBvhData.file("other/lafan1/bvhio_file1_lafan1.bvh");
        Path out = dir.resolve("mixed.html");
        CommandRun run = CommandRun.of("view", cmu.toString(), lafan.toString(), "-q", "-o", out.toString());
        assertEquals(0, run.exitCode(), run.err());
        assertEquals("retarget: warning: " + lafan + " is at 30.00 frames/s, " + cmu + " at 120.0: the page shows its"
                + " frame nearest the first's time\n", run.err());
        JsonNode clips = page(out).data().get("clips");
        assertEquals(1 / 120.0, clips.get(0).get("frameTime").asDouble(), 1e-6);
        assertEquals(1 / 30.0, clips.get(1).get("frameTime").asDouble(), 1e-6);
        // the page's rule, as the browser check applies it
        List<Motion> motions = List.of(BvhReader.read(cmu).motion(), BvhReader.read(lafan).motion());
        assertEquals(25, ViewerCheck.clipFrame(motions, 1, 100));
        assertEquals(100, ViewerCheck.clipFrame(motions, 0, 100));
        assertEquals(motions.get(1).frameCount() - 1, ViewerCheck.clipFrame(motions, 1, 20_000), "held at its end");
    }

    @Test
    void badInputGetsTheSameAnswersAsEveryCommand() throws IOException {
        Path out = dir.resolve("view.html");
        Files.writeString(out, "old page");
        Path missing = dir.resolve("missing.bvh");
        assertEquals(new CommandRun(4, "", "retarget: " + missing + ": no such file\n"),
                CommandRun.of("view", DEMO, missing.toString(), "-o", out.toString()));
        assertEquals(new CommandRun(2, "", "retarget: " + dir + ": is a folder, expected a .bvh file\n"),
                CommandRun.of("view", dir.toString(), "-o", out.toString()));
        Path broken = Fixtures.write(dir, "broken.bvh", "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n}\n");
        CommandRun bad = CommandRun.of("view", broken.toString(), "-o", out.toString());
        assertEquals(3, bad.exitCode(), bad.err());
        assertEquals("retarget: " + broken + ":5: expected 3 numbers after OFFSET of \"Hips\", found 2 numbers and then \"}\"\n",
                bad.err());
        assertEquals(1, bad.err().lines().count(), bad.err());
        assertEquals("old page", Files.readString(out), "a failed run leaves the old page");

        byte[] demo = Files.readAllBytes(Path.of(DEMO));
        assertEquals(new CommandRun(2, "", "retarget: -o " + DEMO + " is the input file; choose another name\n"),
                CommandRun.of("view", DEMO, "-o", DEMO));
        assertArrayEquals(demo, Files.readAllBytes(Path.of(DEMO)));
        assertEquals(new CommandRun(2, "", "retarget: --labels has 1 names for 2 input files\n"),
                CommandRun.of("view", DEMO, DEMO, "--labels", "a", "-o", out.toString()));
        assertEquals(new CommandRun(2, "", "retarget: Invalid value for option '--up-axis': expected y or z, was 'x'\n"),
                CommandRun.of("view", DEMO, "--up-axis", "x", "-o", out.toString()));
        CommandRun noOutput = CommandRun.of("view", DEMO);
        assertEquals(2, noOutput.exitCode());
        assertTrue(noOutput.err().startsWith("retarget: Missing required option: '--output=OUT.html'"), noOutput.err());
        assertEquals(new CommandRun(2, "", "retarget: --contact-threshold must be a finite number > 0, was 0.0\n"),
                CommandRun.of("view", DEMO, "--contact-threshold", "0", "-o", out.toString()));
    }

    @Test
    void aFileWithoutFramesHasNothingToShow() throws IOException {
        Path noMotion = SharedBvhData.file("edge/no_motion/raz_anim_no_motion_section.bvh");
        CommandRun run = CommandRun.of("view", noMotion.toString(), "-o", dir.resolve("v.html").toString());
        assertEquals(3, run.exitCode(), run.err());
        assertEquals(1, run.err().lines().filter(l -> !l.startsWith("retarget: warning:")).count(), run.err());
    }
}
