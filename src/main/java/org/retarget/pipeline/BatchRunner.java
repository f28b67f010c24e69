package org.retarget.pipeline;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import java.io.IOException;
import java.io.Writer;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.OptionalDouble;
import java.util.Set;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.function.Consumer;
import org.retarget.files.AtomicFile;
import org.retarget.files.CsvFields;
import org.retarget.files.Json;

/**
 * Retargets a library of files: plans the jobs (inputs searched recursively, outputs mirroring them
 * under one folder), splits them into shards, runs them in parallel in this JVM with a per-file
 * function (so any method plugs in), keeps going when a file fails, and writes the summary as CSV
 * and JSON.
 *
 * <p>Output paths: a file {@code F/sub/x.bvh} found under an input folder {@code F} goes to
 * {@code OUTDIR/sub/x.bvh}; an input file given by name goes to {@code OUTDIR/<its name>}. Two inputs
 * mapping to one output, or an output that is an input, are refused before anything runs. When
 * {@code OUTDIR} lies inside an input folder, the files under {@code OUTDIR} (earlier outputs) are not
 * inputs of that folder; an input folder inside {@code OUTDIR} is read whole. A file reached through
 * two inputs ({@code lib} and {@code lib/sub}) is one job, as first reached.
 */
public final class BatchRunner {

    /** One file of a batch: read {@code input}, write {@code output}. */
    public record Job(Path input, Path output) {
    }

    /** What the per-file work reports for a written file. */
    public record Outcome(int frames, OptionalDouble residual, OptionalDouble transferResidual) {
    }

    /** The per-file work: read, retarget, write (atomically). Exceptions fail that file only. */
    @FunctionalInterface
    public interface FileJob {
        Outcome run(Path input, Path output) throws Exception;
    }

    /** How one file ended. */
    public enum Status {
        OK, SKIPPED, FAILED;

        @Override
        public String toString() {
            return name().toLowerCase(Locale.ROOT);
        }
    }

    /**
     * One row of the summary.
     *
     * @param file    the input path
     * @param output  the output path
     * @param message why it failed or was skipped; empty when written
     * @param frames  frames written (0 when failed, or skipped without a record of the earlier run; the
     *                summary files leave it empty then)
     * @param seconds wall time of this file
     */
    public record FileResult(Path file, Path output, Status status, int frames, double seconds,
            OptionalDouble residual, OptionalDouble transferResidual, String message) {
    }

    /**
     * The whole batch.
     *
     * @param files   one row per job, in job order
     * @param seconds wall time of the batch
     * @param threads worker threads used
     */
    public record Summary(List<FileResult> files, double seconds, int threads) {
        public Summary {
            files = List.copyOf(files);
        }

        public long count(Status status) {
            return files.stream().filter(f -> f.status() == status).count();
        }
    }

    private BatchRunner() {
    }

    /**
     * The jobs for {@code inputs} (files, or folders searched recursively for {@code *.bvh}, any
     * case), outputs under {@code outputDir}, sorted by input path. Throws {@link NoSuchFileException}
     * for an input that does not exist and {@link IllegalArgumentException} when two inputs map to
     * one output or an output would replace an input.
     */
    public static List<Job> plan(List<Path> inputs, Path outputDir) throws IOException {
        Path outAbs = outputDir.toAbsolutePath().normalize();
        List<Job> jobs = new ArrayList<>();
        Set<Path> seen = new HashSet<>();
        for (Path in : inputs) {
            Path inAbs = in.toAbsolutePath().normalize();
            boolean outputsInside = Files.isDirectory(in) && outAbs.startsWith(inAbs) && !outAbs.equals(inAbs);
            for (BvhLibrary.Entry e : BvhLibrary.under(List.of(in))) {
                Path file = e.file().toAbsolutePath().normalize();
                if (!(outputsInside && file.startsWith(outAbs)) && seen.add(file)) {
                    jobs.add(new Job(e.file(), outputDir.resolve(e.relative())));
                }
            }
        }
        jobs.sort((a, b) -> a.input().toString().compareTo(b.input().toString()));
        Map<Path, Path> byOutput = new HashMap<>();
        for (Job j : jobs) {
            Path key = j.output().toAbsolutePath().normalize();
            Path other = byOutput.put(key, j.input());
            if (other != null) {
                throw new IllegalArgumentException(other + " and " + j.input() + " would both be written to "
                        + j.output());
            }
            if (AtomicFile.sameFile(j.input(), j.output())) {
                throw new IllegalArgumentException("the output " + j.output() + " would replace its input");
            }
        }
        return jobs;
    }

    /**
     * Shard {@code index} (1-based) of {@code count}: jobs {@code index-1}, {@code index-1+count}, …
     * of the sorted list. The shards are disjoint and together cover every job, provided every shard
     * sees the same inputs.
     */
    public static List<Job> shard(List<Job> jobs, int index, int count) {
        if (count < 1 || index < 1 || index > count) {
            throw new IllegalArgumentException("shard " + index + "/" + count + " does not exist");
        }
        List<Job> mine = new ArrayList<>();
        for (int k = index - 1; k < jobs.size(); k += count) {
            mine.add(jobs.get(k));
        }
        return mine;
    }

    /** {@link #run(List, int, boolean, FileJob, Consumer, BatchLog)} without a log. */
    public static Summary run(List<Job> jobs, int threads, boolean skipExisting, FileJob work,
            Consumer<FileResult> onEach) {
        return run(jobs, threads, skipExisting, work, onEach, null);
    }

    /**
     * Runs every job on {@code threads} worker threads. With {@code skipExisting}, a job whose output
     * exists is skipped (outputs are written atomically, so an existing one is complete) when
     * {@code log} (may be null) has no record of it made with other settings; a skipped file carries
     * the figures its record holds, and an output made with other settings is made again. Every
     * written file is recorded in {@code log}. {@code onEach} is called once per finished file, from
     * the worker threads.
     */
    public static Summary run(List<Job> jobs, int threads, boolean skipExisting, FileJob work,
            Consumer<FileResult> onEach, BatchLog log) {
        long start = System.nanoTime();
        int n = Math.max(1, Math.min(threads, Math.max(1, jobs.size())));
        ExecutorService pool = Executors.newFixedThreadPool(n);
        try {
            List<Future<FileResult>> futures = new ArrayList<>();
            for (Job job : jobs) {
                futures.add(pool.submit(() -> {
                    FileResult r = runOne(job, skipExisting, work, log);
                    onEach.accept(r);
                    return r;
                }));
            }
            List<FileResult> results = new ArrayList<>();
            for (Future<FileResult> f : futures) {
                try {
                    results.add(f.get());
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                    throw new IllegalStateException("batch interrupted", e);
                } catch (ExecutionException e) {
                    throw new IllegalStateException("batch bookkeeping failed", e.getCause());
                }
            }
            return new Summary(results, (System.nanoTime() - start) / 1e9, n);
        } finally {
            pool.shutdownNow();
        }
    }

    private static FileResult runOne(Job job, boolean skipExisting, FileJob work, BatchLog log) {
        long t0 = System.nanoTime();
        String redone = "";
        if (skipExisting && Files.exists(job.output())) {
            BatchLog.Entry made = log == null ? null : log.latest(job.output());
            if (made == null) {
                return new FileResult(job.input(), job.output(), Status.SKIPPED, 0, 0, OptionalDouble.empty(),
                        OptionalDouble.empty(), "output exists");
            }
            if (made.settings().equals(log.settings())) {
                return new FileResult(job.input(), job.output(), Status.SKIPPED, made.frames(), made.seconds(),
                        made.residual(), made.transferResidual(), "output exists (same settings; figures of that run)");
            }
            redone = "made again: the output existed with other settings (" + made.settings() + ")";
        }
        try {
            Outcome o = work.run(job.input(), job.output());
            double seconds = (System.nanoTime() - t0) / 1e9;
            if (log != null) {
                log.record(job.output(), o, seconds);
            }
            return new FileResult(job.input(), job.output(), Status.OK, o.frames(), seconds,
                    o.residual(), o.transferResidual(), redone);
        } catch (Exception | StackOverflowError | OutOfMemoryError e) {
            String message = e.getMessage() == null || e instanceof NullPointerException
                    || e instanceof Error ? e.toString() : e.getMessage();
            return new FileResult(job.input(), job.output(), Status.FAILED, 0, (System.nanoTime() - t0) / 1e9,
                    OptionalDouble.empty(), OptionalDouble.empty(), message.replace('\n', ' '));
        }
    }

    /** The summary as a fixed-width table, one row per file and a totals line. */
    public static String table(Summary s) {
        int width = "file".length();
        for (FileResult r : s.files()) {
            width = Math.max(width, r.file().toString().length());
        }
        StringBuilder b = new StringBuilder();
        String format = "%-" + width + "s  %7s  %8s  %9s  %9s  %-7s  %s%n";
        b.append(String.format(Locale.ROOT, format, "file", "frames", "seconds", "residual", "transfer", "status",
                "message"));
        for (FileResult r : s.files()) {
            boolean hasFigures = r.status() == Status.OK || r.frames() > 0;
            b.append(String.format(Locale.ROOT, format, r.file(), hasFigures ? r.frames() : "-",
                    !hasFigures && r.status() == Status.SKIPPED ? "-" : String.format(Locale.ROOT, "%.2f", r.seconds()),
                    number(r.residual()), number(r.transferResidual()), r.status(), r.message()).stripTrailing())
                    .append('\n');
        }
        b.append(String.format(Locale.ROOT, "%d file%s: %d written, %d skipped, %d failed; %.2f s on %d thread%s%n",
                s.files().size(), s.files().size() == 1 ? "" : "s", s.count(Status.OK), s.count(Status.SKIPPED),
                s.count(Status.FAILED), s.seconds(), s.threads(), s.threads() == 1 ? "" : "s"));
        return b.toString();
    }

    private static String number(OptionalDouble x) {
        return x.isPresent() ? String.format(Locale.ROOT, "%.5f", x.getAsDouble()) : "-";
    }

    /** Writes {@code <base>.csv} and {@code <base>.json} into {@code folder}, atomically. */
    public static void writeSummary(Summary s, Path folder, String base) throws IOException {
        AtomicFile.writeText(folder.resolve(base + ".csv"), out -> writeCsv(s, out));
        ObjectMapper json = Json.mapper().enable(SerializationFeature.INDENT_OUTPUT);
        Map<String, Object> root = new LinkedHashMap<>();
        root.put("files", s.files().size());
        root.put("written", s.count(Status.OK));
        root.put("skipped", s.count(Status.SKIPPED));
        root.put("failed", s.count(Status.FAILED));
        root.put("seconds", s.seconds());
        root.put("threads", s.threads());
        List<Map<String, Object>> rows = new ArrayList<>();
        for (FileResult r : s.files()) {
            Map<String, Object> row = new LinkedHashMap<>();
            row.put("file", r.file().toString());
            row.put("output", r.output().toString());
            row.put("status", r.status().toString());
            row.put("frames", r.status() == Status.OK || r.frames() > 0 ? r.frames() : null);
            row.put("seconds", r.seconds());
            row.put("residual", r.residual().isPresent() ? r.residual().getAsDouble() : null);
            row.put("transferResidual", r.transferResidual().isPresent() ? r.transferResidual().getAsDouble() : null);
            row.put("message", r.message());
            rows.add(row);
        }
        root.put("results", rows);
        AtomicFile.writeText(folder.resolve(base + ".json"), out -> json.writeValue(out, root));
    }

    private static void writeCsv(Summary s, Writer out) throws IOException {
        out.write("file,output,status,frames,seconds,residual,transfer_residual,message\n");
        for (FileResult r : s.files()) {
            out.write(String.join(",", CsvFields.quote(r.file().toString()), CsvFields.quote(r.output().toString()), r.status().toString(),
                    r.status() == Status.OK || r.frames() > 0 ? Integer.toString(r.frames()) : "", String.format(Locale.ROOT, "%.4f", r.seconds()),
                    r.residual().isPresent() ? Double.toString(r.residual().getAsDouble()) : "",
                    r.transferResidual().isPresent() ? Double.toString(r.transferResidual().getAsDouble()) : "",
                    CsvFields.quote(r.message())));
            out.write('\n');
        }
    }
}
