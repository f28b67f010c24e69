package org.retarget.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.retarget.bvh.SharedBvhData;
import picocli.CommandLine;

class RepresentCommandTest {
    private static final String CMU_25 = "cmu/01_02_25frames.bvh";

    static int run(StringWriter err, Object command, String... args) {
        CommandLine cl = new CommandLine(command);
        cl.setErr(new PrintWriter(err, true));
        cl.setOut(new PrintWriter(new StringWriter(), true));
        return cl.execute(args);
    }

    @Test
    void writesARowPerFrameAndVertex(@TempDir Path dir) throws Exception {
        Path out = dir.resolve("rep.csv");
        StringWriter err = new StringWriter();
        assertEquals(0, run(err, new RepresentCommand(), SharedBvhData.file(CMU_25).toString(), "-o", out.toString()), err.toString());
        List<String> lines = Files.readAllLines(out);
        assertEquals("frame,joint,representation,v1,v2,v3", lines.get(0));
        // 25 frames × (38 vertices + 1 position row for Hips)
        assertEquals(1 + 25 * 39, lines.size());
        assertTrue(lines.get(1).startsWith("0,Hips,position,"), lines.get(1));
        assertTrue(lines.get(2).startsWith("0,Hips,euler,"), lines.get(2));
        long vt = lines.stream().filter(l -> l.contains(",vector-torsion,")).count();
        assertEquals(25 * 28, vt, "38 vertices, 10 in R");
        for (String l : lines.subList(1, lines.size())) {
            String[] f = l.split(",", -1);
            assertEquals(6, f.length, l);
            if (f[2].equals("vector-torsion")) {
                double zeta = Double.parseDouble(f[3]);
                double omega = Double.parseDouble(f[4]);
                assertTrue(zeta >= 0 && zeta <= 180, l);
                assertTrue(omega >= 0 && omega < 360, l);
                assertEquals("", f[5]);
            }
        }
        assertTrue(lines.get(lines.size() - 1).startsWith("24,RThumb_End,vector-torsion,"));
        assertTrue(err.toString().contains("10 of 38 vertices in R"), err.toString());
    }

    @Test
    void aBoneThatChangesLengthIsWarnedAboutWithReadableNumbers(@TempDir Path dir) throws Exception {
        Path walk = SharedBvhData.file("other/misc/walk-cycle.bvh");
        StringWriter err = new StringWriter();
        assertEquals(0, run(err, new RepresentCommand(), walk.toString(), "-o", dir.resolve("rep.csv").toString()),
                err.toString());
        String warning = err.toString().lines().filter(l -> l.contains("changes length")).findFirst().orElse("");
        assertTrue(warning.matches("retarget: warning: \\S+walk-cycle\\.bvh: bone LeftWrist changes length by up to"
                + " 6\\.30e-05 units \\(\\d\\.\\de-\\d\\d x height\\) \\(position channels on a joint outside R\\);"
                + " .*"), err.toString());
    }

    @Test
    void decimalsOutsideTheirRangeAreRefusedWithTheValue(@TempDir Path dir) throws Exception {
        Path in = Fixtures.write(dir, "small.bvh", Fixtures.SMALL);
        CommandRun run = CommandRun.of("represent", in.toString(), "-o", dir.resolve("r.csv").toString(),
                "--decimals", "18");
        assertEquals(new CommandRun(2, "", "retarget: --decimals must be between 0 and 17, was 18\n"), run);
    }

    @Test
    void endSitesCanBeLeftOut(@TempDir Path dir) throws Exception {
        Path out = dir.resolve("rep.csv");
        StringWriter err = new StringWriter();
        assertEquals(0, run(err, new RepresentCommand(), SharedBvhData.file(CMU_25).toString(), "-o", out.toString(), "--no-end-sites",
                "--ancestors", "literal", "-q"));
        List<String> lines = Files.readAllLines(out);
        assertEquals(1 + 25 * 32, lines.size());
        assertTrue(lines.stream().noneMatch(l -> l.contains("_End,")));
        assertTrue(err.toString().contains("coincident ancestors"), err.toString());
    }

    @Test
    void inspectPrintsTheDegreesOfFreedom() {
        CommandLine cl = RetargetCommand.commandLine();
        StringWriter out = new StringWriter();
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(new StringWriter(), true));
        assertEquals(0, cl.execute("inspect", SharedBvhData.file(CMU_25).toString()));
        String text = out.toString();
        assertTrue(text.matches("(?s).*rho \\(Euler angles\\) +93 .*"), text);
        assertTrue(text.matches("(?s).*rho' --ancestors literal +69 .* 66 if v0 counts as an ancestor.*"), text);
        assertTrue(text.matches("(?s).*rho' --ancestors skip-zero-length +72 .*R = 10 joints.*"), text);
    }

    @Test
    void anUnknownRuleIsAUsageError() {
        UserError e = org.junit.jupiter.api.Assertions.assertThrows(UserError.class,
                () -> RepresentCommand.parseRule("parents"));
        assertEquals(ExitCode.USAGE, e.exitCode());
        assertTrue(e.getMessage().contains("skip-zero-length or literal"), e.getMessage());
    }
}
