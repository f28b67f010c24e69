package org.retarget.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/**
 * What every command owes its user: help that lists the exit codes and formats cleanly, no command
 * replacing a file it reads, and one readable line for file-system failures.
 */
class CommandSafetyTest {
    @TempDir
    Path dir;

    private Path small() throws IOException {
        return Fixtures.write(dir, "small.bvh", Fixtures.SMALL);
    }

    @Test
    void everyHelpListsTheExitCodesAndPrintsNoPicocliWarning() {
        List<String> commands = RetargetCommand.commandLine().getSubcommands().keySet().stream().toList();
        assertTrue(commands.containsAll(List.of("inspect", "represent", "render", "contacts", "stats", "check")),
                commands.toString());
        PrintStream systemErr = System.err;
        ByteArrayOutputStream captured = new ByteArrayOutputStream();
        try {
            System.setErr(new PrintStream(captured, true, StandardCharsets.UTF_8));
            for (String c : Stream.concat(Stream.of(""), commands.stream()).toList()) {
                CommandRun run = c.isEmpty() ? CommandRun.of("--help") : CommandRun.of(c, "--help");
                assertEquals(0, run.exitCode(), c);
                assertTrue(run.out().contains("Exit codes:"), c + ":\n" + run.out());
                for (ExitCode code : ExitCode.values()) {
                    assertTrue(run.out().contains("  " + code.code() + "   " + code.meaning()), c + " lacks " + code);
                }
                assertEquals("", run.err(), c);
            }
        } finally {
            System.setErr(systemErr);
        }
        assertEquals("", captured.toString(StandardCharsets.UTF_8));
    }

    @Test
    void everyOptionTakingAValueShowsAnExample() {
        List<String> missing = new ArrayList<>();
        CommandLine top = RetargetCommand.commandLine();
        List<CommandLine> all = new ArrayList<>(List.of(top));
        all.addAll(top.getSubcommands().values());
        for (CommandLine c : all) {
            for (CommandLine.Model.OptionSpec o : c.getCommandSpec().options()) {
                if (o.arity().max() > 0 && !String.join(" ", o.description()).contains("e.g.")) {
                    missing.add(c.getCommandName() + " " + o.longestName());
                }
            }
        }
        assertEquals(List.of(), missing);
    }

    @Test
    void renderRefusesToWriteOverAnInput() throws IOException {
        Path in = small();
        byte[] before = Files.readAllBytes(in);
        CommandRun png = CommandRun.of("render", in.toString(), "--frame", "0", "-o", in.toString());
        assertEquals(new CommandRun(2, "", "retarget: -o " + in + " is the input file; choose another name\n"), png);
        CommandRun gif = CommandRun.of("render", in.toString(), "--gif", in.toString());
        assertEquals(new CommandRun(2, "", "retarget: --gif " + in + " is the input file; choose another name\n"), gif);
        assertArrayEquals(before, Files.readAllBytes(in));
    }

    @Test
    void aDashIsNotTakenForAFileName() throws IOException {
        Path in = small();
        assertEquals(new CommandRun(2, "", "retarget: --output -: writing to standard output is not supported; give a"
                + " file name\n"), CommandRun.of(in.toString(), "--method", "transfer", "-o", "-"));
        assertEquals(2, CommandRun.of("represent", in.toString(), "-o", "-").exitCode());
        assertEquals(2, CommandRun.of("stats", in.toString(), "-o", "-").exitCode());
        assertEquals(2, CommandRun.of(in.toString(), "--method", "transfer", "-d", "-").exitCode());
        assertFalse(Files.exists(Path.of("-")));
    }

    @Test
    void checkRefusesToWriteItsCsvOverTheMotion() throws IOException {
        Path in = small();
        Path db = dir.resolve("db");
        assertEquals(0, CommandRun.of("stats", in.toString(), "-o", db.toString(), "--no-png", "-q").exitCode());
        byte[] before = Files.readAllBytes(in);
        CommandRun run = CommandRun.of("check", in.toString(), "--against", db.toString(), "--csv", in.toString());
        assertEquals(new CommandRun(2, "", "retarget: --csv " + in + " is the input file; choose another name\n"), run);
        assertArrayEquals(before, Files.readAllBytes(in));
        Path json = db.resolve("database.json");
        byte[] database = Files.readAllBytes(json);
        CommandRun overDb = CommandRun.of("check", in.toString(), "--against", db.toString(), "--csv", json.toString());
        assertEquals(2, overDb.exitCode(), overDb.err());
        assertArrayEquals(database, Files.readAllBytes(json));
    }

    @Test
    void checkAgainstADatabaseOfOtherJointNamesSaysSo() throws IOException {
        Path in = small();
        Path db = dir.resolve("db");
        assertEquals(0, CommandRun.of("stats", in.toString(), "-o", db.toString(), "--no-png", "-q").exitCode());
        Path other = Fixtures.write(dir, "other.bvh", Fixtures.SMALL.replace("LeftArm", "Arm_L").replace("Head", "Skull"));
        CommandRun run = CommandRun.of("check", other.toString(), "--against", db.toString());
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(run.out().contains(" sampled frames from 1 file; "), run.out());
        assertTrue(run.out().endsWith("\nnone of the 3 joints is in the database (joints match by exact name); use a"
                + " database of the same naming convention, or one made with 'retarget stats --group normalised'\n"),
                run.out());
    }

    @Test
    void checkNamesAnUnreadableDatabaseInOneLine() throws IOException {
        Path in = small();
        Path db = Files.createDirectories(dir.resolve("db"));
        Files.writeString(db.resolve("database.json"), "garbage\n");
        CommandRun run = CommandRun.of("check", in.toString(), "--against", db.toString());
        assertEquals(4, run.exitCode());
        assertTrue(run.err().startsWith("retarget: " + db.resolve("database.json") + ":1:1: not valid JSON: "),
                run.err());
        assertEquals(1, run.err().lines().count(), run.err());
        Files.writeString(db.resolve("database.json"), "{\"format\": \"retarget-angle-database-1\"}");
        CommandRun noOptions = CommandRun.of("check", in.toString(), "--against", db.toString());
        assertEquals(4, noOptions.exitCode());
        assertTrue(noOptions.err().startsWith("retarget: " + db.resolve("database.json") + ": bad sampling options: "),
                noOptions.err());
        assertEquals(1, noOptions.err().lines().count(), noOptions.err());
    }

    @Test
    void theTargetSkeletonFileIsNeverTheOutput() throws IOException {
        Path in = small();
        Path other = Fixtures.write(dir, "other.bvh", Fixtures.SMALL);
        byte[] before = Files.readAllBytes(other);
        CommandRun run = CommandRun.of(in.toString(), "--method", "transfer", "--target-skeleton", other.toString(),
                "-o", other.toString());
        assertEquals(new CommandRun(2, "", "retarget: --output " + other + " is the input file; choose another name\n"),
                run);
        assertArrayEquals(before, Files.readAllBytes(other));
    }

    @Test
    void fileSystemFailuresAreOneLineWithTheReason() throws IOException {
        Path in = small();
        Path folder = Files.createDirectories(dir.resolve("folder"));
        CommandRun toFolder = CommandRun.of(in.toString(), "--method", "transfer", "-q", "-o", folder.toString());
        assertEquals(new CommandRun(4, "", "retarget: " + folder + ": is a folder, expected a file name\n"), toFolder);
        Path file = Files.writeString(dir.resolve("plain.txt"), "x");
        CommandRun underFile = CommandRun.of(in.toString(), "--method", "transfer", "-q", "-o",
                file.resolve("x.bvh").toString());
        assertEquals(new CommandRun(4, "", "retarget: " + file + ": exists and is not a folder\n"), underFile);
        try (Stream<Path> files = Files.list(dir)) {
            assertEquals(List.of("folder", "plain.txt", "small.bvh"),
                    files.map(p -> p.getFileName().toString()).sorted().toList());
        }
        try (Stream<Path> files = Files.list(folder)) {
            assertFalse(files.findAny().isPresent());
        }
    }

    /** A command with a bug, to see what the user gets. */
    @CommandLine.Command(name = "boom")
    static final class Boom implements java.util.concurrent.Callable<Integer> {
        @CommandLine.Option(names = "--verbose")
        boolean verbose;

        @Override
        public Integer call() {
            throw new IllegalStateException("index 3 out of bounds");
        }
    }

    @Test
    void everySubcommandTakesVerboseForTheStackTrace() throws IOException {
        Path bad = Fixtures.write(dir, "bad.bvh", "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 zero 0\n");
        for (String c : List.of("inspect", "represent", "render", "contacts", "stats", "check")) {
            List<String> args = new ArrayList<>(List.of(c, bad.toString()));
            args.addAll(switch (c) {
                case "represent" -> List.of("-o", dir.resolve("r.csv").toString());
                case "render" -> List.of("--frame", "0", "-o", dir.resolve("r.png").toString());
                case "stats" -> List.of("-o", bad.toString()); // a file where a folder is expected
                case "check" -> List.of("--against", dir.resolve("nothing").toString());
                default -> List.of();
            });
            CommandRun quiet = CommandRun.of(args.toArray(String[]::new));
            args.add("--verbose");
            CommandRun verbose = CommandRun.of(args.toArray(String[]::new));
            assertTrue(quiet.exitCode() > 1 && quiet.exitCode() == verbose.exitCode(), c + ": " + quiet + verbose);
            assertEquals(1, quiet.err().lines().count(), c + ": " + quiet.err());
            assertTrue(verbose.err().contains("\tat org.retarget."), c + ": " + verbose.err());
        }
    }

    @Test
    void anInternalErrorIsOneLineWithoutVerboseAndAStackTraceWith() {
        for (boolean verbose : new boolean[] {false, true}) {
            CommandLine cl = RetargetCommand.commandLine();
            cl.addSubcommand("boom", new Boom());
            java.io.StringWriter err = new java.io.StringWriter();
            cl.setErr(new java.io.PrintWriter(err, true));
            int code = verbose ? cl.execute("boom", "--verbose") : cl.execute("boom");
            assertEquals(1, code);
            if (verbose) {
                assertTrue(err.toString().startsWith("retarget: internal error: java.lang.IllegalStateException: index 3"
                        + " out of bounds\njava.lang.IllegalStateException"), err.toString());
                assertTrue(err.toString().contains("\tat org.retarget.cli.CommandSafetyTest$Boom.call"), err.toString());
            } else {
                assertEquals("retarget: internal error: java.lang.IllegalStateException: index 3 out of bounds (a bug:"
                        + " please run again with --verbose and report the stack trace)\n", err.toString());
            }
        }
    }

    @CommandLine.Command(name = "hungry")
    static final class Hungry implements java.util.concurrent.Callable<Integer> {
        @Override
        public Integer call() {
            throw new OutOfMemoryError("Java heap space");
        }
    }

    @Test
    void runningOutOfMemoryIsOneLineSayingWhatToDo() {
        CommandLine cl = RetargetCommand.commandLine();
        cl.addSubcommand("hungry", new Hungry());
        java.io.StringWriter err = new java.io.StringWriter();
        cl.setErr(new java.io.PrintWriter(err, true));
        assertEquals(1, RetargetCommand.execute(cl, "hungry"));
        assertEquals("retarget: out of memory (Java heap space); give Java more, e.g. JAVA_OPTS=-Xmx4g"
                + " scripts/retarget ..., or use fewer --jobs\n", err.toString());
    }

    @Test
    void outputIsUtf8EvenUnderTheCLocale() throws Exception {
        Path in = small();
        ProcessBuilder pb = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-cp", System.getProperty("java.class.path"), RetargetCommand.class.getName(), "inspect", in.toString());
        pb.environment().put("LC_ALL", "C");
        pb.environment().put("LANG", "C");
        pb.redirectErrorStream(true);
        Process p = pb.start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertEquals(0, p.waitFor(), out);
        assertTrue(out.contains("a bone Parent→Joint is the OFFSET of Joint"), out);
    }

    @Test
    void scalingTheRootAlongADoubtfulUpAxisIsWarnedAbout() throws IOException {
        Path in = Fixtures.write(dir, "feet.bvh", Fixtures.SMALL.replace("OFFSET 0 -8 0", "OFFSET 0 -8 -0.5"));
        CommandRun z = CommandRun.of(in.toString(), "--method", "transfer", "--root-translation", "scale",
                "--up-axis", "z", "-q", "-o", dir.resolve("z.bvh").toString());
        assertEquals(0, z.exitCode(), z.err());
        assertEquals("retarget: warning: " + in + ": the rest pose's hip height (Hips) along z is 0.500, 2.9 % of the"
                + " skeleton's height, so --root-translation scale uses a doubtful ratio: the rest pose stands along y"
                + " (9.00): check --up-axis y\n", z.err());
        CommandRun y = CommandRun.of(in.toString(), "--method", "transfer", "--root-translation", "scale",
                "-q", "-o", dir.resolve("y.bvh").toString());
        assertEquals(new CommandRun(0, "", ""), y);
    }

    @Test
    void describeNamesTheReasonAFileSystemExceptionLeftOut() {
        assertEquals("/a/b: no such file or folder",
                RetargetCommand.describe(new java.nio.file.NoSuchFileException("/a/b")));
        assertEquals("/a/b: permission denied",
                RetargetCommand.describe(new java.nio.file.AccessDeniedException("/a/b")));
        assertEquals("/a -> /b: Is a directory",
                RetargetCommand.describe(new java.nio.file.FileSystemException("/a", "/b", "Is a directory")));
        assertEquals("disk full", RetargetCommand.describe(new IOException("disk full")));
    }

    @Test
    void outputsAndReportsOntoSymbolicLinksAreWrittenThroughAndTheLinksStay() throws IOException {
        Path in = small();
        Path realOut = dir.resolve("real.bvh");
        Path realReport = dir.resolve("real.json");
        Path out = Files.createSymbolicLink(dir.resolve("out.bvh"), realOut.getFileName());
        Path report = Files.createSymbolicLink(dir.resolve("report.json"), realReport.getFileName());
        CommandRun run = CommandRun.of(in.toString(), "-o", out.toString(), "--scale", "all=1.2", "--report",
                report.toString());
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(Files.isSymbolicLink(out) && Files.isSymbolicLink(report));
        assertTrue(Files.readString(realOut).startsWith("HIERARCHY"));
        assertTrue(Files.readString(realReport).startsWith("{"));
    }
}
