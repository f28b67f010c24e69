package org.retarget.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Set;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.Consumer;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.retarget.bvh.BvhFile;
import org.retarget.bvh.BvhReader;
import org.retarget.pipeline.BatchLog;
import org.retarget.pipeline.BatchRunner;
import picocli.CommandLine;
import org.retarget.pipeline.Progress;
import org.retarget.pipeline.Retargeted;
import org.retarget.pipeline.Retargeter;
import org.retarget.pipeline.RootTranslation;
import org.retarget.skeleton.MorphologySpec;

/** {@code retarget IN... -d OUTDIR}: the batch mode of {@link RetargetCommand}. */
final class BatchRun {
    private static final Pattern SHARD = Pattern.compile("(\\d+)/(\\d+)");

    private BatchRun() {
    }

    static int run(RetargetCommand c, List<MorphologySpec> specs) throws IOException {
        PrintWriter out = c.spec.commandLine().getOut();
        PrintWriter err = c.spec.commandLine().getErr();
        int threads = c.jobs != null ? Arguments.atLeast("--jobs", c.jobs, 1) : Runtime.getRuntime().availableProcessors();
        int[] shard = c.shard == null ? null : parseShard(c.shard);
        if (c.method == RetargetCommand.Method.DGP && c.dgpOptions.report != null) {
            throw new UserError(ExitCode.USAGE, "--report is for one file; a batch writes its summary to "
                    + c.outputDir.resolve("summary.json"));
        }
        Outputs.refuseDash("-d", c.outputDir);
        if (Files.exists(c.outputDir) && !Files.isDirectory(c.outputDir)) {
            throw new UserError(ExitCode.USAGE, "-d " + c.outputDir + " is a file; expected a folder");
        }
        // one thread per job when the jobs fill the cores; the output is the same either way
        Retargeter retargeter = c.retargeter(true, Runtime.getRuntime().availableProcessors() / threads);
        if (c.targetSkeleton != null) {
            c.otherSkeleton();
        }
        List<BatchRunner.Job> jobs;
        try {
            jobs = BatchRunner.plan(c.inputs, c.outputDir);
        } catch (NoSuchFileException e) {
            throw new UserError(ExitCode.IO_ERROR, e.getMessage(), e);
        } catch (IllegalArgumentException e) {
            throw new UserError(ExitCode.USAGE, e.getMessage(), e);
        }
        if (c.targetSkeleton != null) {
            for (BatchRunner.Job job : jobs) {
                Outputs.checkOutput("-d", job.output(), List.of(c.targetSkeleton));
            }
        }
        if (jobs.isEmpty()) {
            throw new UserError(ExitCode.USAGE, "no .bvh files in " + String.join(", ",
                    c.inputs.stream().map(Path::toString).toList()));
        }
        c.warnIfNoEdit(specs);
        int total = jobs.size();
        if (shard != null) {
            jobs = BatchRunner.shard(jobs, shard[0], shard[1]);
        }

        BatchRunner.FileJob work = (in, outPath) -> {
            BvhFile file = BvhReader.read(in, c.positionChannels.reading);
            Inputs.printWarnings(file, err);
            c.warnIfUpAxisDoubtful(in, file.motion(), err);
            Retargeted r;
            try {
                r = retargeter.retarget(file.motion(), c.morphology(file.motion(), specs));
            } catch (RootTranslation.NoHipHeight e) {
                throw new UserError(ExitCode.USAGE, RetargetCommand.noHipHeight(e), e);
            }
            Outputs.writeBvh(outPath, r.motion(), file, c.decimals, c.positionChannels.reading, err);
            return new BatchRunner.Outcome(r.motion().frameCount(), r.residual(), r.transferResidual());
        };
        Consumer<BatchRunner.FileResult> report = r -> {
            if (r.status() == BatchRunner.Status.FAILED) {
                synchronized (err) {
                    String m = r.message();
                    err.println("retarget: failed: " + (m.startsWith(r.file() + ":") ? m : r.file() + ": " + m));
                    err.flush();
                }
            }
        };
        BatchRunner.Summary summary;
        AtomicLong done = new AtomicLong();
        try (BatchLog log = BatchLog.open(c.outputDir, settings(c));
                Progress.Tracker bar = ConsoleProgress.of(c.spec, c.quietOption.quiet).start("files", jobs.size())) {
            summary = BatchRunner.run(jobs, threads, c.skipExisting, work, r -> {
                report.accept(r);
                bar.stepTo(done.incrementAndGet());
            }, log);
        }
        String base = shard == null ? "summary" : "summary-shard-" + shard[0] + "-of-" + shard[1];
        BatchRunner.writeSummary(summary, c.outputDir, base);
        if (!c.quietOption.quiet) {
            out.print(BatchRunner.table(summary));
            if (shard != null) {
                out.printf("shard %d/%d: %d of %d files%n", shard[0], shard[1], jobs.size(), total);
            }
            out.println("summary: " + c.outputDir.resolve(base + ".csv") + ", " + c.outputDir.resolve(base + ".json"));
            out.flush();
        }
        return summary.count(BatchRunner.Status.FAILED) > 0 ? ExitCode.SOME_FAILED.code() : ExitCode.OK.code();
    }

    /** Options that do not change what a file's output is. */
    private static final Set<String> NOT_SETTINGS = Set.of("--output-dir", "--jobs", "--skip-existing", "--shard",
            "--quiet", "--verbose", "--help", "--version");

    /**
     * The options a batch's outputs depend on, as given (sorted by option, repeated values such as
     * {@code --scale} in their order): what {@link BatchLog} records with each output.
     */
    static String settings(RetargetCommand c) {
        List<String> options = new ArrayList<>();
        List<CommandLine.Model.OptionSpec> matched = new ArrayList<>(c.spec.commandLine().getParseResult()
                .matchedOptions());
        matched.sort(Comparator.comparing(CommandLine.Model.OptionSpec::longestName));
        for (CommandLine.Model.OptionSpec o : matched) {
            if (NOT_SETTINGS.contains(o.longestName())) {
                continue;
            }
            if (o.originalStringValues().isEmpty() || o.arity().max() == 0) {
                options.add(o.longestName());
            }
            for (String v : o.arity().max() == 0 ? List.<String>of() : o.originalStringValues()) {
                options.add(o.longestName() + "=" + v);
            }
        }
        return options.isEmpty() ? "(defaults)" : BatchLog.settingsOf(options);
    }

    /** {@code I/N} with {@code 1 <= I <= N}. */
    static int[] parseShard(String text) {
        Matcher m = SHARD.matcher(text.trim());
        if (m.matches()) {
            try {
                int i = Integer.parseInt(m.group(1));
                int n = Integer.parseInt(m.group(2));
                if (n >= 1 && i >= 1 && i <= n) {
                    return new int[] {i, n};
                }
            } catch (NumberFormatException e) {
                // too many digits: reported below
            }
        }
        throw new UserError(ExitCode.USAGE, "--shard must be I/N with 1 <= I <= N, e.g. 2/8, was '" + text + "'");
    }
}
