package org.retarget.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.retarget.bvh.BvhFile;
import org.retarget.bvh.BvhWriter;
import org.retarget.bvh.PositionReading;
import org.retarget.files.AtomicFile;
import org.retarget.skeleton.Motion;

/** Writing outputs atomically. */
final class Outputs {
    private Outputs() {
    }

    /**
     * Refuses (exit code 2) an output of {@code option} that names one of the existing
     * {@code inputs}, so no command ever replaces what it reads, and {@code -} (standard output
     * is not written to: a file named "-" would be a surprise).
     */
    static void checkOutput(String option, Path output, List<Path> inputs) throws IOException {
        refuseDash(option, output);
        for (Path in : inputs) {
            if (Files.exists(in) && AtomicFile.sameFile(in, output)) {
                throw new UserError(ExitCode.USAGE, option + " " + output + " is the input file"
                        + (in.equals(output) ? "" : " " + in) + "; choose another name");
            }
        }
    }

    /** {@code -} is no output name: standard output is not written to, and a file "-" would surprise. */
    static void refuseDash(String option, Path output) {
        if (output.toString().equals("-")) {
            throw new UserError(ExitCode.USAGE, option + " -: writing to standard output is not supported;"
                    + " give a file name");
        }
    }

    /**
     * Writes the result {@code motion} of {@code source}: with {@code --decimals} ({@code decimals}
     * not null) rounded to that many places; else with the file's usual places
     * ({@link BvhFile#plainDecimals()}, at least {@link BvhWriter#DEFAULT_DECIMALS}), the values it
     * wrote with an exponent kept as they were where unchanged. The writer's warnings (how position
     * channels below the root are written for {@code reading}, the input's, {@link BvhWriter#warningsTo})
     * go to {@code err}, naming {@code target}.
     */
    static void writeBvh(Path target, Motion motion, BvhFile source, Integer decimals, PositionReading reading,
            PrintWriter err) throws IOException {
        BvhWriter writer = (decimals != null ? BvhWriter.withDecimals(Math.min(decimals, BvhWriter.MAX_DECIMALS))
                : BvhWriter.withDecimals(Math.max(BvhWriter.DEFAULT_DECIMALS, source.plainDecimals())).keeping(source))
                .readBackBy(reading).warningsTo(w -> {
                    synchronized (err) {
                        err.println("retarget: warning: " + target + ": " + w
                                + (w.endsWith(BvhWriter.READ_BACK_ADDED) ? "; --position-channels replace reads them as"
                                + " written" : "")
                                + (w.endsWith(BvhWriter.READ_OTHERWISE_BY_DEFAULT) ? ": read it back with"
                                + " --position-channels " + reading : ""));
                        err.flush();
                    }
                });
        AtomicFile.writeText(target, out -> writer.write(motion, out));
    }
}
