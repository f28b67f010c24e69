package org.retarget.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import org.retarget.bvh.BvhFile;
import org.retarget.bvh.BvhFormatException;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.BvhWriter;
import org.retarget.files.AtomicFile;
import org.retarget.skeleton.Motion;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code retarget IN.bvh -o OUT.bvh}: adapts a motion to a changed morphology. */
@Command(name = "retarget", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        sortOptions = false, usageHelpAutoWidth = true,
        description = {"Adapts a BVH motion to a character of another morphology, keeping contacts.",
            "Distance-based retargeting after Hengeveld & Mucherino (WCO 2021)."},
        exitCodeListHeading = "%nExit codes:%n",
        exitCodeList = {"0:success",
            "1:internal error (a bug: please report it with --verbose output)",
            "2:bad command line: unknown option, bad value, missing argument",
            "3:an input file is not valid BVH (the message names file and line)",
            "4:a file could not be read or written",
            "5:batch: some files failed, the others were written"})
public final class RetargetCommand implements Callable<Integer> {

    @Parameters(index = "0", paramLabel = "IN.bvh", description = "The motion to retarget.")
    Path input;

    @Option(names = {"-o", "--output"}, paramLabel = "OUT.bvh", required = true,
            description = "Where to write the result (never the input; written to a temporary file, then moved).")
    Path output;

    @Option(names = "--method", paramLabel = "METHOD", defaultValue = "transfer",
            description = "transfer: the original Euler angles on the new skeleton (default: ${DEFAULT-VALUE}).")
    String method;

    @Option(names = "--decimals", paramLabel = "N",
            description = "Decimal places of written motion values (default: as many as the input used, at least 6).")
    Integer decimals;

    @Option(names = "--verbose", description = "Print stack traces of errors.")
    boolean verbose;

    @Option(names = {"-q", "--quiet"}, description = "Print nothing but errors.")
    boolean quiet;

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        if (AtomicFile.sameFile(input, output)) {
            throw new UserError(ExitCode.USAGE, "--output " + output + " is the input file; choose another name");
        }
        BvhFile file = Inputs.read(input);
        printWarnings(file);
        Motion result = file.motion();
        int places = decimals != null ? decimals : Math.max(BvhWriter.DEFAULT_DECIMALS, file.valueDecimals());
        Outputs.writeBvh(output, result, places);
        if (!quiet) {
            spec.commandLine().getErr().printf("retarget: wrote %s (%d frames)%n", output, result.frameCount());
        }
        return ExitCode.OK.code();
    }

    private void printWarnings(BvhFile file) {
        PrintWriter err = spec.commandLine().getErr();
        for (String w : file.warnings()) {
            err.println("retarget: warning: " + w);
        }
    }

    /** Builds the command line with its subcommands and error handling; used by main and tests. */
    public static CommandLine commandLine() {
        CommandLine cl = new CommandLine(new RetargetCommand());
        cl.setExecutionExceptionHandler((ex, commandLine, parseResult) -> {
            boolean verbose = parseResult.hasMatchedOption("--verbose");
            PrintWriter err = commandLine.getErr();
            ExitCode code;
            String message;
            if (ex instanceof UserError u) {
                code = u.exitCode();
                message = u.getMessage();
            } else if (ex instanceof BvhFormatException b) {
                code = ExitCode.BAD_INPUT;
                message = b.getMessage();
            } else if (ex instanceof IOException || ex instanceof UncheckedIOException) {
                code = ExitCode.IO_ERROR;
                message = ex.getMessage();
            } else {
                code = ExitCode.FAILED;
                message = "internal error: " + ex;
            }
            err.println("retarget: " + message);
            if (verbose || code == ExitCode.FAILED) {
                ex.printStackTrace(err);
            }
            err.flush();
            return code.code();
        });
        return cl;
    }

    public static void main(String[] args) {
        System.setProperty("java.awt.headless", "true");
        System.exit(commandLine().execute(args));
    }

    /** Reading inputs with user-facing errors. */
    static final class Inputs {
        private Inputs() {
        }

        static BvhFile read(Path path) {
            if (!Files.exists(path)) {
                throw new UserError(ExitCode.IO_ERROR, path + ": no such file");
            }
            if (Files.isDirectory(path)) {
                throw new UserError(ExitCode.USAGE, path + ": is a folder, expected a .bvh file");
            }
            return BvhReader.read(path);
        }

        static List<String> names(List<Path> paths) {
            List<String> names = new ArrayList<>();
            for (Path p : paths) {
                names.add(p.toString());
            }
            return names;
        }
    }

    /** Writing outputs atomically. */
    static final class Outputs {
        private Outputs() {
        }

        static void writeBvh(Path target, Motion motion, int decimals) throws IOException {
            BvhWriter writer = BvhWriter.withDecimals(Math.min(decimals, BvhWriter.MAX_DECIMALS));
            AtomicFile.writeText(target, out -> writer.write(motion, out));
        }
    }
}
