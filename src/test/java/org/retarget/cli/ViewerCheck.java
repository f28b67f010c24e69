package org.retarget.cli;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.retarget.bvh.BvhReader;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * Opens a page of {@code retarget view} in headless Chromium with {@code ?check=N} and compares the
 * joint positions it writes into {@code <pre id="positions">} with the project's forward kinematics;
 * fails on any console message or uncaught error (except Chromium's software-GL performance notices).
 * Used by {@code ViewerBrowserTest} and, through {@link #main}, by {@code scripts/check-viewer}.
 */
public final class ViewerCheck {
    /** Page and FK positions may differ by this much (file units): sin/cos may differ in the last bit. */
    public static final double TOLERANCE = 1e-9;
    private static final Pattern PRE = Pattern.compile("<pre id=\"(positions|errors|timing|ui)\"[^>]*>(.*?)</pre>",
            Pattern.DOTALL);
    private static final Pattern CONSOLE = Pattern.compile(":CONSOLE[:(]\\d*\\)?\\]? \"(.*)\", source: (.*)$");
    /** SwiftShader's notice that compositing reads the canvas back: no error of the page. */
    private static final String GL_PERFORMANCE_NOTICE = "GL Driver Message (OpenGL, Performance";

    private ViewerCheck() {
    }

    /** What the page wrote in check mode and what the browser logged. */
    public record Dump(String positions, List<String> errors, String timing, String ui, double wallMillis) {
    }

    /** The comparison of one frame: the largest position difference and every problem found. */
    public record Result(int frame, double maxDifference, int joints, List<String> problems, Dump dump) {
        public boolean ok() {
            return problems.isEmpty() && maxDifference <= TOLERANCE;
        }
    }

    /** Chromium: {@code $CHROMIUM}, else {@code chromium} or {@code chromium-browser} on the PATH. */
    public static Optional<Path> findChromium() {
        String env = System.getenv("CHROMIUM");
        if (env != null && !env.isBlank()) {
            Path p = Path.of(env);
            return Files.isExecutable(p) ? Optional.of(p) : Optional.empty();
        }
        String path = System.getenv().getOrDefault("PATH", "");
        for (String dir : path.split(java.io.File.pathSeparator)) {
            for (String name : List.of("chromium", "chromium-browser")) {
                Path p = Path.of(dir.isEmpty() ? "." : dir, name);
                if (Files.isExecutable(p)) {
                    return Optional.of(p);
                }
            }
        }
        return Optional.empty();
    }

    /** The headless Chromium command for {@code url}, with a throwaway profile. */
    static List<String> command(Path chromium, Path profile, String url, String... extra) {
        List<String> cmd = new ArrayList<>(List.of(chromium.toString(), "--headless", "--no-sandbox",
                "--user-data-dir=" + profile, "--enable-unsafe-swiftshader", "--enable-logging=stderr", "--v=0",
                "--hide-scrollbars", "--no-first-run", "--enable-precise-memory-info"));
        cmd.addAll(List.of(extra));
        cmd.add(url);
        return cmd;
    }

    /** Opens {@code page?query} in headless Chromium and reads what the page wrote. */
    public static Dump open(Path chromium, Path page, String query) throws IOException, InterruptedException {
        return open(chromium, page.toAbsolutePath().toUri() + "?" + query);
    }

    /** Opens {@code url} in headless Chromium with {@code flags} besides ours and reads what the page wrote. */
    public static Dump open(Path chromium, String url, String... flags) throws IOException, InterruptedException {
        Path profile = Files.createTempDirectory("retarget-chromium");
        Path out = profile.resolve("dom.html");
        Path err = profile.resolve("stderr.txt");
        try {
            List<String> extra = new ArrayList<>(List.of(flags));
            extra.add("--dump-dom");
            long start = System.nanoTime();
            Process p = new ProcessBuilder(command(chromium, profile.resolve("profile"), url, extra.toArray(String[]::new)))
                    .redirectOutput(out.toFile()).redirectError(err.toFile()).start();
            if (!p.waitFor(120, TimeUnit.SECONDS)) {
                p.destroyForcibly();
                throw new IOException("chromium did not finish within 120 s on " + url);
            }
            double wall = (System.nanoTime() - start) / 1e6;
            String dom = Files.readString(out, StandardCharsets.UTF_8);
            String positions = "";
            String timing = "";
            String ui = "";
            List<String> errors = new ArrayList<>();
            Matcher m = PRE.matcher(dom);
            while (m.find()) {
                String text = unescape(m.group(2)).strip();
                switch (m.group(1)) {
                    case "positions" -> positions = text;
                    case "timing" -> timing = text;
                    case "ui" -> ui = text;
                    default -> {
                        if (!text.isEmpty()) {
                            errors.addAll(text.lines().toList());
                        }
                    }
                }
            }
            for (String line : Files.readAllLines(err, StandardCharsets.UTF_8)) {
                Matcher c = CONSOLE.matcher(line);
                if (c.find() && !c.group(1).contains(GL_PERFORMANCE_NOTICE)) {
                    errors.add("console: " + c.group(1));
                }
            }
            if (p.exitValue() != 0) {
                errors.add("chromium exited with " + p.exitValue());
            }
            return new Dump(positions, errors, timing, ui, wall);
        } finally {
            deleteTree(profile);
        }
    }

    /** Checks frame {@code frame} of {@code page}, a view of {@code files} (in order). */
    public static Result check(Path chromium, Path page, List<Path> files, int frame)
            throws IOException, InterruptedException {
        Dump dump = open(chromium, page, "check=" + frame);
        List<String> problems = new ArrayList<>(dump.errors());
        double max = 0;
        int joints = 0;
        if (dump.positions().isEmpty()) {
            problems.add("no positions written");
            return new Result(frame, Double.NaN, 0, problems, dump);
        }
        JsonNode clips = new ObjectMapper().readTree(dump.positions()).get("clips");
        if (clips == null || clips.size() != files.size()) {
            problems.add("expected " + files.size() + " clips, the page wrote " + (clips == null ? 0 : clips.size()));
            return new Result(frame, Double.NaN, 0, problems, dump);
        }
        List<Motion> motions = new ArrayList<>();
        for (Path f : files) {
            motions.add(BvhReader.read(f).motion());
        }
        for (int i = 0; i < files.size(); i++) {
            JsonNode clip = clips.get(i);
            Motion m = motions.get(i);
            Skeleton s = m.skeleton();
            int expectedFrame = clipFrame(motions, i, frame);
            String name = files.get(i).getFileName().toString();
            if (!clip.path("file").asText().equals(name)) {
                problems.add("clip " + i + " is " + clip.path("file").asText() + ", expected " + name);
            }
            if (clip.path("frame").asInt(-1) != expectedFrame) {
                problems.add(name + ": the page shows frame " + clip.path("frame").asInt(-1) + ", expected " + expectedFrame);
                continue;
            }
            double[] x = new ForwardKinematics(s).compute(m.frame(expectedFrame)).positions();
            JsonNode positions = clip.path("joints");
            // a name that repeats in a file (the reader warns) stands for its first vertex, as everywhere
            java.util.Set<String> names = new java.util.LinkedHashSet<>();
            for (int v = 0; v < s.vertexCount(); v++) {
                names.add(s.name(v));
            }
            if (positions.size() != names.size()) {
                problems.add(name + ": " + positions.size() + " joints in the page, " + names.size() + " in the file");
            }
            for (int v = 0; v < s.vertexCount(); v++) {
                if (s.indexOf(s.name(v)) != v) {
                    continue;
                }
                JsonNode p = positions.get(s.name(v));
                if (p == null || p.size() != 3) {
                    problems.add(name + ": no position for " + s.name(v));
                    continue;
                }
                for (int a = 0; a < 3; a++) {
                    max = Math.max(max, Math.abs(p.get(a).asDouble() - x[3 * v + a]));
                }
                joints++;
            }
        }
        if (max > TOLERANCE) {
            problems.add(String.format(Locale.ROOT, "positions differ from FK by up to %.3g (tolerance %.1g)", max,
                    TOLERANCE));
        }
        return new Result(frame, max, joints, problems, dump);
    }

    /** The frame clip {@code i} shows at the first clip's frame {@code n} (the page's rule, docs/viewer.md). */
    static int clipFrame(List<Motion> motions, int i, int n) {
        double first = motions.get(0).frameTimeSeconds();
        Motion m = motions.get(i);
        long f = m.frameTimeSeconds() == first || !(m.frameTimeSeconds() > 0) ? n
                : Math.round(n * first / m.frameTimeSeconds());
        return (int) Math.min(f, m.frameCount() - 1);
    }

    private static String unescape(String html) {
        return html.replace("&lt;", "<").replace("&gt;", ">").replace("&quot;", "\"").replace("&#39;", "'")
                .replace("&nbsp;", "\u00a0").replace("&amp;", "&");
    }

    private static void deleteTree(Path dir) {
        try (var walk = Files.walk(dir)) {
            walk.sorted(java.util.Comparator.reverseOrder()).forEach(p -> {
                try {
                    Files.deleteIfExists(p);
                } catch (IOException e) {
                    // a leftover temporary file is no failure of the check
                }
            });
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /**
     * Load time of pages: {@code rounds} rounds, each opening every page once in turn (alternated, so
     * the machine's load falls on all alike) at {@code ?check=0&bench=1}; one line per page with its
     * size and the medians of the page's own figures (navigation start to ready, decoding, the cost
     * of one frame) and of Chromium's wall time (with its start-up).
     */
    static List<String> time(Path chromium, List<Path> pages, int rounds) throws IOException, InterruptedException {
        List<List<JsonNode>> timings = new ArrayList<>();
        List<List<Double>> walls = new ArrayList<>();
        for (int i = 0; i < pages.size(); i++) {
            timings.add(new ArrayList<>());
            walls.add(new ArrayList<>());
        }
        ObjectMapper json = new ObjectMapper();
        for (int r = 0; r < rounds; r++) {
            for (int i = 0; i < pages.size(); i++) {
                Dump d = open(chromium, pages.get(i), "check=0&bench=1");
                if (!d.errors().isEmpty() || d.timing().isEmpty()) {
                    throw new IOException(pages.get(i) + ": " + d.errors() + " " + d.timing());
                }
                timings.get(i).add(json.readTree(d.timing()));
                walls.get(i).add(d.wallMillis());
            }
        }
        List<String> lines = new ArrayList<>();
        for (int i = 0; i < pages.size(); i++) {
            List<JsonNode> t = timings.get(i);
            lines.add(String.format(Locale.ROOT, "%s: %.2f MB; medians of %d: ready %.0f ms (decoding %.0f ms),"
                    + " JavaScript heap %.0f MB, one frame %.3f ms of JavaScript, %.1f ms with drawing; chromium %.0f ms",
                    pages.get(i).getFileName(), Files.size(pages.get(i)) / 1e6, rounds, median(t, "readyMs"),
                    median(t, "decodeMs"), median(t, "heapMB"),
                    median(t, "updateMsPerFrame"), median(t, "drawMsPerFrame"),
                    median(walls.get(i).stream().mapToDouble(Double::doubleValue).toArray())));
        }
        return lines;
    }

    private static double median(List<JsonNode> timings, String field) {
        return median(timings.stream().mapToDouble(t -> t.path(field).asDouble(Double.NaN)).toArray());
    }

    private static double median(double[] values) {
        double[] v = values.clone();
        java.util.Arrays.sort(v);
        return v.length % 2 == 1 ? v[v.length / 2] : (v[v.length / 2 - 1] + v[v.length / 2]) / 2;
    }

    /**
     * Every {@code .bvh} file under {@code folder}: a page of it alone (written by the command, in
     * {@code work}), checked at its middle frame. Files the command refuses are counted, not failed.
     * One line per file, then the spread: the largest difference, the page sizes per frame.
     */
    static boolean all(Path chromium, Path folder, Path work) throws IOException, InterruptedException {
        List<Path> files;
        try (var walk = Files.walk(folder)) {
            files = walk.filter(f -> f.toString().endsWith(".bvh") && Files.isRegularFile(f)).sorted().toList();
        }
        int checked = 0;
        int refused = 0;
        int failed = 0;
        double max = 0;
        List<Double> bytesPerFrame = new ArrayList<>();
        for (Path f : files) {
            Path page = work.resolve("page.html");
            java.io.StringWriter err = new java.io.StringWriter();
            picocli.CommandLine cl = RetargetCommand.commandLine();
            cl.setErr(new java.io.PrintWriter(err, true));
            int code = cl.execute("view", f.toString(), "-q", "-o", page.toString());
            if (code != 0) {
                refused++;
                System.out.println(folder.relativize(f) + ": refused, " + err.toString().strip().replace('\n', ' '));
                continue;
            }
            Motion m = BvhReader.read(f).motion();
            Result r = check(chromium, page, List.of(f), m.frameCount() / 2);
            checked++;
            failed += r.ok() ? 0 : 1;
            max = Math.max(max, r.maxDifference());
            bytesPerFrame.add((double) Files.size(page) / m.frameCount());
            System.out.printf(Locale.ROOT, "%s: frame %d, %d joints, max |page - FK| = %s, %.2f MB%s%n",
                    folder.relativize(f), r.frame(), r.joints(), r.maxDifference(), Files.size(page) / 1e6,
                    r.ok() ? "" : "  FAILED: " + String.join("; ", r.problems()));
        }
        System.out.printf(Locale.ROOT, "%d files: %d pages checked, %d failed, %d refused by the command (bad input);"
                + " largest |page - FK| %s%n", files.size(), checked, failed, refused, max);
        return failed == 0;
    }

    /**
     * {@code ViewerCheck PAGE.html FRAME[,FRAME...] IN.bvh...}: checks the page at each frame; one
     * line per frame; exits 1 on any difference or console message, 2 without Chromium.
     * {@code ViewerCheck --time ROUNDS PAGE.html...}: {@link #time}. {@code ViewerCheck --all FOLDER WORKDIR}:
     * {@link #all}.
     */
    public static void main(String[] args) throws Exception {
        if (args.length < 3) {
            System.err.println("usage: ViewerCheck PAGE.html FRAME[,FRAME...] IN.bvh...  |  ViewerCheck --time ROUNDS PAGE.html...");
            System.exit(2);
        }
        Optional<Path> chromium = findChromium();
        if (chromium.isEmpty()) {
            System.err.println("check-viewer: no chromium on the PATH (apt-get install chromium) nor in $CHROMIUM");
            System.exit(2);
        }
        if (args[0].equals("--all")) {
            System.exit(all(chromium.get(), Path.of(args[1]), Path.of(args[2])) ? 0 : 1);
        }
        if (args[0].equals("--time")) {
            List<Path> pages = new ArrayList<>();
            for (int i = 2; i < args.length; i++) {
                pages.add(Path.of(args[i]));
            }
            time(chromium.get(), pages, Integer.parseInt(args[1])).forEach(System.out::println);
            return;
        }
        Path page = Path.of(args[0]);
        List<Path> files = new ArrayList<>();
        for (int i = 2; i < args.length; i++) {
            files.add(Path.of(args[i]));
        }
        boolean ok = true;
        for (String f : args[1].split(",")) {
            Result r = check(chromium.get(), page, files, Integer.parseInt(f.trim()));
            System.out.printf(Locale.ROOT, "%s frame %d: %d joint positions, max |page - FK| = %s%s%n",
                    page.getFileName(), r.frame(), r.joints(), r.maxDifference(),
                    r.ok() ? "" : "  FAILED: " + String.join("; ", r.problems()));
            ok &= r.ok();
        }
        System.exit(ok ? 0 : 1);
    }
}
