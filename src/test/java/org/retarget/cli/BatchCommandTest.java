package org.retarget.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.FileTime;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.retarget.bvh.BvhReader;

class BatchCommandTest {
    @TempDir
    Path dir;

    private Path library() throws IOException {
        Path lib = dir.resolve("lib");
        Files.createDirectories(lib.resolve("sub"));
        Fixtures.write(lib, "a.bvh", Fixtures.SMALL);
        Fixtures.write(lib.resolve("sub"), "b.bvh", Fixtures.SMALL.replace("OFFSET 2 0 0", "OFFSET 2.5 0 0"));
        Fixtures.write(lib.resolve("sub"), "broken.bvh", "HIERARCHY\nROOT Hips\n");
        return lib;
    }

    @Test
    void oneBadFileFailsAloneWithExitCode5() throws IOException {
        Path lib = library();
        Path out = dir.resolve("out");
        CommandRun run = CommandRun.of(lib.toString(), "-d", out.toString(), "--method", "transfer",
                "--scale", "LeftShoulder=0.5", "--jobs", "2");
        assertEquals(5, run.exitCode(), run.err());
        Path broken = lib.resolve("sub/broken.bvh");
        assertEquals("retarget: failed: " + broken + ":2: expected { after ROOT Hips, found the end of the file\n",
                run.err());
        assertTrue(Files.exists(out.resolve("a.bvh")));
        assertTrue(Files.exists(out.resolve("sub/b.bvh")));
        assertFalse(Files.exists(out.resolve("sub/broken.bvh")));
        assertEquals(0.5 * 2.5, BvhReader.read(out.resolve("sub/b.bvh")).motion().skeleton()
                .offset(BvhReader.read(out.resolve("sub/b.bvh")).motion().skeleton().indexOf("LeftArm"), 0), 1e-12);
        assertTrue(run.out().contains("3 files: 2 written, 0 skipped, 1 failed"), run.out());
        assertTrue(run.out().lines().anyMatch(l -> l.startsWith(broken.toString()) && l.contains(" failed ")),
                run.out());
        List<String> csv = Files.readAllLines(out.resolve("summary.csv"));
        assertEquals(4, csv.size());
        assertTrue(csv.stream().anyMatch(l -> l.startsWith(broken + ",") && l.contains(",failed,")), csv.toString());
        assertTrue(Files.readString(out.resolve("summary.json")).contains("\"failed\" : 1"));
    }

    @Test
    void quietStillNamesRepairedFilesOnStderrAndNothingElse() throws IOException {
        Path lib = Files.createDirectories(dir.resolve("lib"));
        Path repaired = Fixtures.write(lib, "short.bvh", Fixtures.SMALL.replace("Frames: 2", "Frames: 3"));
        CommandRun run = CommandRun.of(lib.toString(), "-d", dir.resolve("out").toString(), "--method", "transfer", "-q");
        assertEquals(0, run.exitCode(), run.err());
        assertEquals("", run.out());
        assertTrue(run.err().startsWith("retarget: warning: " + repaired + ":"), run.err());
        assertEquals(1, run.err().lines().count(), run.err());
    }

    @Test
    void skipExistingResumes() throws IOException {
        Path lib = library();
        Files.delete(lib.resolve("sub/broken.bvh"));
        Path out = dir.resolve("out");
        CommandRun first = CommandRun.of(lib.toString(), "-d", out.toString(), "--method", "transfer", "-q");
        assertEquals(0, first.exitCode(), first.err());
        assertEquals("", first.out());
        FileTime old = FileTime.fromMillis(1_000_000_000L);
        Files.setLastModifiedTime(out.resolve("a.bvh"), old);
        Files.delete(out.resolve("sub/b.bvh"));
        CommandRun second = CommandRun.of(lib.toString(), "-d", out.toString(), "--method", "transfer",
                "--skip-existing");
        assertEquals(0, second.exitCode(), second.err());
        assertEquals(old, Files.getLastModifiedTime(out.resolve("a.bvh")));
        assertTrue(Files.exists(out.resolve("sub/b.bvh")));
        assertTrue(second.out().contains("2 files: 1 written, 1 skipped, 0 failed"), second.out());
        // the resumed summary carries the skipped file's figures from the first run
        String csv = Files.readString(out.resolve("summary.csv"));
        assertTrue(csv.matches("(?s).*\n\"?[^\n]*a\\.bvh\"?,[^\n]*,skipped,2,[0-9.]+,.*"), csv);
    }

    @Test
    void skipExistingRedoesOutputsMadeWithOtherSettings() throws IOException {
        Path lib = library();
        Files.delete(lib.resolve("sub/broken.bvh"));
        Path out = dir.resolve("out");
        assertEquals(0, CommandRun.of(lib.toString(), "-d", out.toString(), "--method", "transfer", "--scale",
                "all=1.5", "-q").exitCode());
        byte[] before = Files.readAllBytes(out.resolve("a.bvh"));
        CommandRun same = CommandRun.of(lib.toString(), "-d", out.toString(), "--scale", "all=1.5", "--method",
                "transfer", "--skip-existing", "--jobs", "1");
        assertTrue(same.out().contains("2 files: 0 written, 2 skipped, 0 failed"), same.out());
        CommandRun other = CommandRun.of(lib.toString(), "-d", out.toString(), "--method", "transfer", "--scale",
                "all=2", "--skip-existing");
        assertEquals(0, other.exitCode(), other.err());
        assertTrue(other.out().contains("2 files: 2 written, 0 skipped, 0 failed"), other.out());
        assertTrue(other.out().contains("made again: the output existed with other settings (--method=transfer"
                + " --scale=all=1.5)"), other.out());
        assertFalse(java.util.Arrays.equals(before, Files.readAllBytes(out.resolve("a.bvh"))));
    }

    @Test
    void shardsWriteTheirOwnSummaries() throws IOException {
        Path lib = library();
        Files.delete(lib.resolve("sub/broken.bvh"));
        Path out = dir.resolve("out");
        CommandRun one = CommandRun.of(lib.toString(), "-d", out.toString(), "--method", "transfer", "--shard", "1/2");
        CommandRun two = CommandRun.of(lib.toString(), "-d", out.toString(), "--method", "transfer", "--shard", "2/2");
        assertEquals(0, one.exitCode(), one.err());
        assertEquals(0, two.exitCode(), two.err());
        assertTrue(one.out().contains("shard 1/2: 1 of 2 files"), one.out());
        assertEquals(2, Files.readAllLines(out.resolve("summary-shard-1-of-2.csv")).size());
        assertEquals(2, Files.readAllLines(out.resolve("summary-shard-2-of-2.csv")).size());
        assertTrue(Files.exists(out.resolve("a.bvh")));
        assertTrue(Files.exists(out.resolve("sub/b.bvh")));
        assertArrayEquals(BvhReader.read(lib.resolve("a.bvh")).motion().values(),
                BvhReader.read(out.resolve("a.bvh")).motion().values(), 0.0);
    }

    @Test
    void batchArgumentErrors() throws IOException {
        Path lib = library();
        String out = dir.resolve("out").toString();
        assertEquals(new CommandRun(2, "", "retarget: -o and -d are exclusive: -o OUT.bvh for one file, -d OUTDIR"
                + " for a batch\n"), CommandRun.of(lib.toString(), "-d", out, "-o", "x.bvh"));
        assertEquals(new CommandRun(2, "", "retarget: --jobs must be >= 1, was 0\n"),
                CommandRun.of(lib.toString(), "-d", out, "--jobs", "0"));
        assertEquals(new CommandRun(2, "", "retarget: --shard must be I/N with 1 <= I <= N, e.g. 2/8, was '3/2'\n"),
                CommandRun.of(lib.toString(), "-d", out, "--shard", "3/2"));
        assertEquals(new CommandRun(2, "", "retarget: --jobs, --skip-existing and --shard need -d OUTDIR\n"),
                CommandRun.of(lib.resolve("a.bvh").toString(), "-o", out + "/a.bvh", "--skip-existing"));
        Path file = Files.writeString(dir.resolve("file.txt"), "x");
        assertEquals(new CommandRun(2, "", "retarget: -d " + file + " is a file; expected a folder\n"),
                CommandRun.of(lib.toString(), "-d", file.toString()));
        Path missing = dir.resolve("nothing");
        assertEquals(new CommandRun(4, "", "retarget: " + missing + ": no such file or folder\n"),
                CommandRun.of(missing.toString(), "-d", out));
        Path empty = Files.createDirectories(dir.resolve("empty"));
        assertEquals(new CommandRun(2, "", "retarget: no .bvh files in " + empty + "\n"),
                CommandRun.of(empty.toString(), "-d", out));
        assertEquals(new CommandRun(2, "", "retarget: the output " + lib.resolve("a.bvh") + " would replace its input\n"),
                CommandRun.of(lib.resolve("a.bvh").toString(), "-d", lib.toString()));
    }
}
