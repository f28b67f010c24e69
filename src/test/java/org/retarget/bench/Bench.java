package org.retarget.bench;

import java.io.PrintStream;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.function.LongSupplier;

/**
 * A tiny benchmark harness for the plain {@code main} programs under {@code org.retarget.bench}
 * (run them with {@code scripts/bench NAME [args]}).
 *
 * <p>Each {@link Task} is a body returning a {@code long} (fold a result of the work into it so the
 * JIT cannot drop the work). {@link #run(List)} runs all tasks <em>side by side</em>: every round
 * runs each task once, in turn, so slow drifts of the machine (other processes, frequency scaling)
 * hit all tasks alike and the ratios between them are meaningful on a shared machine. First
 * {@code warmupRounds} unmeasured rounds, then {@code rounds} measured ones; each result reports
 * the median and the minimum wall time of one call.
 *
 * <p>Typical use:
 * <pre>{@code
 * Bench bench = Bench.fromArgs(args);            // --warmup N --rounds N, rest in bench.rest()
 * List<Bench.Result> r = bench.run(List.of(
 *     Bench.task("lines", bytes, () -> countLines(file)),
 *     Bench.task("read", bytes, () -> BvhReader.read(file).motion().frameCount())));
 * bench.print(r, "lines");                      // aligned lines, ratios to "lines"
 * }</pre>
 */
public final class Bench {

    /** One thing to measure: a name, the bytes one call processes (0 if not meaningful), a body. */
    public record Task(String name, long bytesPerCall, LongSupplier body) { }

    /**
     * Times of one task, in nanoseconds per call. {@code samplesNanos} is owned by the result
     * (sorted ascending).
     */
    public record Result(String name, long bytesPerCall, long[] samplesNanos) {

        /** Median time of one call in nanoseconds (mean of the two middle samples if even). */
        public double medianNanos() {
            int n = samplesNanos.length;
            return n % 2 == 1 ? samplesNanos[n / 2]
                    : 0.5 * (samplesNanos[n / 2 - 1] + samplesNanos[n / 2]);
        }

        /** Fastest call in nanoseconds. */
        public double minNanos() {
            return samplesNanos[0];
        }

        /** Throughput at the median time in MB/s (10^6 bytes per second), NaN without a size. */
        public double medianMegabytesPerSecond() {
            return bytesPerCall <= 0 ? Double.NaN : bytesPerCall / medianNanos() * 1e3;
        }

        /** This result's median divided by {@code baseline}'s median. */
        public double ratioTo(Result baseline) {
            return medianNanos() / baseline.medianNanos();
        }
    }

    private final int warmupRounds;
    private final int rounds;
    private final List<String> rest;
    private long sink;

    private Bench(int warmupRounds, int rounds, List<String> rest) {
        if (warmupRounds < 0) {
            throw new IllegalArgumentException("--warmup must be >= 0, was " + warmupRounds);
        }
        if (rounds < 1) {
            throw new IllegalArgumentException("--rounds must be >= 1, was " + rounds);
        }
        this.warmupRounds = warmupRounds;
        this.rounds = rounds;
        this.rest = List.copyOf(rest);
    }

    /** A harness with the given numbers of unmeasured and measured rounds. */
    public static Bench of(int warmupRounds, int rounds) {
        return new Bench(warmupRounds, rounds, List.of());
    }

    /**
     * A harness configured from command-line arguments: {@code --warmup N} (default 5) and
     * {@code --rounds N} (default 15) are taken out, the other arguments are kept in {@link #rest()}.
     */
    public static Bench fromArgs(String... args) {
        int warmup = 5;
        int rounds = 15;
        List<String> rest = new ArrayList<>();
        for (int i = 0; i < args.length; i++) {
            String a = args[i];
            if ((a.equals("--warmup") || a.equals("--rounds")) && i + 1 < args.length) {
                int value = Integer.parseInt(args[++i]);
                if (a.equals("--warmup")) {
                    warmup = value;
                } else {
                    rounds = value;
                }
            } else {
                rest.add(a);
            }
        }
        return new Bench(warmup, rounds, rest);
    }

    /** A task; {@code bytesPerCall} may be 0 when throughput means nothing for it. */
    public static Task task(String name, long bytesPerCall, LongSupplier body) {
        return new Task(name, bytesPerCall, body);
    }

    /** The command-line arguments that were not harness options. */
    public List<String> rest() {
        return rest;
    }

    /** Number of measured rounds. */
    public int rounds() {
        return rounds;
    }

    /** Measures one task alone. */
    public Result run(Task task) {
        return run(List.of(task)).get(0);
    }

    /** Measures the tasks side by side (interleaved, one call of each per round), in the given order. */
    public List<Result> run(List<Task> tasks) {
        for (int r = 0; r < warmupRounds; r++) {
            for (Task t : tasks) {
                sink += t.body().getAsLong();
            }
        }
        long[][] samples = new long[tasks.size()][rounds];
        for (int r = 0; r < rounds; r++) {
            for (int i = 0; i < tasks.size(); i++) {
                long start = System.nanoTime();
                sink += tasks.get(i).body().getAsLong();
                samples[i][r] = System.nanoTime() - start;
            }
        }
        List<Result> results = new ArrayList<>(tasks.size());
        for (int i = 0; i < tasks.size(); i++) {
            Arrays.sort(samples[i]);
            Task t = tasks.get(i);
            results.add(new Result(t.name(), t.bytesPerCall(), samples[i]));
        }
        return results;
    }

    /** Prints the results to standard output, with ratios to the result named {@code baselineName}. */
    public void print(List<Result> results, String baselineName) {
        print(System.out, results, baselineName);
    }

    /**
     * Prints one aligned line per result: median and min in ms, MB/s at the median, and the ratio of
     * its median to the baseline's median (omitted when {@code baselineName} is null).
     */
    public void print(PrintStream out, List<Result> results, String baselineName) {
        Result baseline = null;
        if (baselineName != null) {
            baseline = results.stream().filter(r -> r.name().equals(baselineName)).findFirst()
                    .orElseThrow(() -> new IllegalArgumentException("no result named " + baselineName
                            + "; results: " + results.stream().map(Result::name).toList()));
        }
        int width = results.stream().mapToInt(r -> r.name().length()).max().orElse(4);
        out.printf(Locale.ROOT, "%-" + width + "s  %11s  %11s  %9s  %s%n", "task", "median ms",
                "min ms", "MB/s", baseline == null ? "" : "ratio to " + baseline.name());
        for (Result r : results) {
            double mbs = r.medianMegabytesPerSecond();
            out.printf(Locale.ROOT, "%-" + width + "s  %11.3f  %11.3f  %9s  %s%n", r.name(),
                    r.medianNanos() / 1e6, r.minNanos() / 1e6,
                    Double.isNaN(mbs) ? "-" : String.format(Locale.ROOT, "%.1f", mbs),
                    baseline == null ? "" : String.format(Locale.ROOT, "%.2f", r.ratioTo(baseline)));
        }
        out.printf(Locale.ROOT, "(%d warm-up + %d measured rounds, side by side; checksum %d)%n",
                warmupRounds, rounds, sink);
    }
}
