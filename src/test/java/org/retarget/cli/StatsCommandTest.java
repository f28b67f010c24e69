package org.retarget.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.retarget.bvh.SharedBvhData;
import picocli.CommandLine;

class StatsCommandTest {
    private static final Path CMU = SharedBvhData.ROOT.resolve("cmu");

    private static int run(StringWriter out, StringWriter err, String... args) {
        CommandLine cl = RetargetCommand.commandLine();
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(err, true));
        return cl.execute(args);
    }

    @Test
    void statsThenCheck(@TempDir Path dir) throws Exception {
        Path a = SharedBvhData.file("cmu/01_02_25frames.bvh");
        Path b = SharedBvhData.file("cmu/02_02_javabvhparser.bvh");
        Path junk = dir.resolve("in");
        Files.createDirectories(junk);
        Files.writeString(junk.resolve("broken.bvh"), "HIERARCHY\nROOT Hips\n");
        Path db = dir.resolve("db");
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        assertEquals(0, run(out, err, "stats", a.toString(), b.toString(), junk.toString(), "-o", db.toString(),
                "--sample", "1", "--repeat", "2", "--seed", "5", "--bin", "2"), err.toString());
        assertTrue(err.toString().contains("broken.bvh"), err.toString());
        assertTrue(err.toString().contains("skipped"), err.toString());
        String text = out.toString();
        assertTrue(text.contains("2 files read, 1 skipped; 324 frames, 324 drawn"), text);
        assertTrue(text.matches("(?s).*\\nLeftHand +LeftForeArm +2 +324 .*"), text);
        List<String> summary = Files.readAllLines(db.resolve("summary.csv"));
        assertTrue(summary.stream().anyMatch(l -> l.startsWith("LeftHand,LeftForeArm,2,324,")), summary.toString());
        for (String name : List.of("overview-Head-Hand-Leg-Foot.png", "fig6-Head-Hand.png", "fig7-Leg-Foot.png",
                "heatmaps/LeftHand.png", "histograms/LeftHand.csv", "database.json")) {
            assertTrue(Files.isRegularFile(db.resolve(name)), name);
        }
        BufferedImage overview = ImageIO.read(db.resolve("overview-Head-Hand-Leg-Foot.png").toFile());
        assertEquals(1520, overview.getWidth());
        assertEquals(960, overview.getHeight());

        // the first file against a database holding all its frames: nothing unnatural
        Path csv = dir.resolve("check.csv");
        out = new StringWriter();
        err = new StringWriter();
        assertEquals(0, run(out, err, "check", a.toString(), "--against", db.toString(), "--rare-mass", "0",
                "--csv", csv.toString()), err.toString());
        assertTrue(out.toString().contains("never 0.00%, unnatural 0.00%"), out.toString());
        List<String> rows = Files.readAllLines(csv);
        assertEquals("joint,frames,never,rare,never_share,rare_share,unnatural_share,rare_threshold", rows.get(0));
        assertEquals(1 + 21, rows.size());
        assertTrue(rows.stream().skip(1).allMatch(l -> l.contains(",25,0,0,")), rows.toString());
    }

    @Test
    void aSecondRunIntoTheSameFolderLeavesNothingOfTheFirst(@TempDir Path dir) throws Exception {
        Path first = Fixtures.write(dir, "first.bvh", Fixtures.SMALL);
        Path second = Fixtures.write(dir, "second.bvh", Fixtures.SMALL.replace("JOINT Head", "JOINT Skull"));
        Path db = dir.resolve("db");
        assertEquals(0, run(new StringWriter(), new StringWriter(), "stats", first.toString(), "-o", db.toString(),
                "--sample", "1", "-q"));
        assertTrue(Files.isRegularFile(db.resolve("histograms/Head_End.csv")));
        assertTrue(Files.isRegularFile(db.resolve("heatmaps/Head_End.png")));
        assertTrue(Files.isRegularFile(db.resolve("fig6-Head-Hand.png")));
        Path mine = Files.writeString(db.resolve("histograms/notes.txt"), "mine");
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        assertEquals(0, run(out, err, "stats", second.toString(), "-o", db.toString(), "--sample", "1", "--no-png"),
                err.toString());
        assertTrue(Files.isRegularFile(db.resolve("histograms/Skull_End.csv")));
        assertFalse(Files.exists(db.resolve("histograms/Head_End.csv")));
        try (java.util.stream.Stream<Path> maps = Files.list(db.resolve("heatmaps"))) {
            assertEquals(List.of(), maps.toList());
        }
        assertFalse(Files.exists(db.resolve("fig6-Head-Hand.png")));
        assertEquals("mine", Files.readString(mine));
        assertTrue(out.toString().contains("files of an earlier run removed"), out.toString());
    }

    @Test
    void checkNeedsAStatisticsFolder(@TempDir Path dir) {
        Path a = SharedBvhData.file("cmu/01_02_25frames.bvh");
        StringWriter err = new StringWriter();
        assertEquals(ExitCode.IO_ERROR.code(), run(new StringWriter(), err, "check", a.toString(), "--against",
                dir.toString()));
        assertTrue(err.toString().contains("not a statistics folder"), err.toString());
    }

    @Test
    void badOptionsAreUsageErrors(@TempDir Path dir) throws java.io.IOException {
        StringWriter err = new StringWriter();
        assertEquals(ExitCode.USAGE.code(), run(new StringWriter(), err, "stats", CMU.toString(), "-o",
                dir.resolve("x").toString(), "--bin", "7"));
        assertTrue(err.toString().contains("--bin: the bin size must divide 180"), err.toString());
        err = new StringWriter();
        assertEquals(ExitCode.USAGE.code(), run(new StringWriter(), err, "stats", CMU.toString(), "-o",
                dir.resolve("x").toString(), "--sample", "0"));
        assertTrue(err.toString().contains("--sample must be in (0, 1]"), err.toString());
        err = new StringWriter();
        assertEquals(ExitCode.USAGE.code(), run(new StringWriter(), err, "stats", CMU.toString(), "-o",
                dir.resolve("x").toString(), "--group", "foo"));
        assertEquals("retarget: --group: unknown grouping \"foo\", expected name or normalised\n", err.toString());
        err = new StringWriter();
        assertEquals(ExitCode.USAGE.code(), run(new StringWriter(), err, "stats", CMU.toString(), "-o",
                dir.resolve("x").toString(), "--min-samples", "-5"));
        assertEquals("retarget: --min-samples must be >= 0, was -5\n", err.toString());
        Path empty = java.nio.file.Files.createDirectories(dir.resolve("empty"));
        err = new StringWriter();
        assertEquals(ExitCode.USAGE.code(), run(new StringWriter(), err, "stats", empty.toString(), "-o",
                dir.resolve("x").toString()));
        assertEquals("retarget: no .bvh files under " + empty + "\n", err.toString());
        assertFalse(Files.exists(dir.resolve("x")));
    }
}
