package org.retarget;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/**
 * The package arrows of STYLE.md, read from the sources' import lines (and fully qualified names in
 * code, not in comments): {@code cli -> pipeline -> bvh, skeleton, dgp, solve, represent, analysis};
 * {@code solve} and {@code skeleton} import nothing of ours; AWT, ImageIO and JFreeChart only in
 * {@code analysis.plot}; picocli and the progress bar only in {@code cli}.
 */
class PackageDependenciesTest {
    private static final Path SOURCES = Path.of("src/main/java/org/retarget");

    /** For each package, the packages of ours it may use. */
    private static final Map<String, Set<String>> ALLOWED = Map.of(
            "cli", Set.of("pipeline", "bvh", "skeleton", "dgp", "solve", "represent", "analysis", "analysis.plot",
                    "files"),
            "pipeline", Set.of("bvh", "skeleton", "dgp", "solve", "represent", "analysis", "files"),
            "analysis", Set.of("skeleton", "represent", "files"),
            "analysis.plot", Set.of("analysis", "skeleton", "represent", "files"),
            "represent", Set.of("skeleton", "files"),
            "dgp", Set.of("skeleton"),
            "bvh", Set.of("skeleton"),
            "skeleton", Set.of(),
            "solve", Set.of(),
            "files", Set.of());

    private static final Pattern OURS = Pattern.compile("org\\.retarget\\.([a-z.]+)\\.[A-Z]");
    private static final Pattern AWT = Pattern.compile("\\b(java\\.awt|javax\\.imageio|org\\.jfree)\\.(?!headless\\b)");
    private static final Pattern CLI_LIBRARIES = Pattern.compile("\\b(picocli|me\\.tongfei)\\.");

    @Test
    void everyArrowPointsTheAllowedWay() throws IOException {
        List<String> violations = new ArrayList<>();
        for (Path file : sources()) {
            String pkg = packageOf(file);
            if (!ALLOWED.containsKey(pkg)) {
                violations.add(file + ": package " + pkg + " is not in the layout");
                continue;
            }
            int n = 0;
            for (String line : Files.readAllLines(file)) {
                n++;
                String code = code(line);
                Matcher m = OURS.matcher(code);
                while (m.find()) {
                    String used = m.group(1);
                    if (!used.equals(pkg) && !ALLOWED.get(pkg).contains(used)) {
                        violations.add(file + ":" + n + ": " + pkg + " uses " + used);
                    }
                }
                if (AWT.matcher(code).find() && !pkg.equals("analysis.plot")) {
                    violations.add(file + ":" + n + ": AWT/ImageIO/JFreeChart outside analysis.plot");
                }
                if (CLI_LIBRARIES.matcher(code).find() && !pkg.equals("cli")) {
                    violations.add(file + ":" + n + ": picocli/progress bar outside cli");
                }
            }
        }
        assertEquals(List.of(), violations);
    }

    /** A string literal naming a long option, e.g. {@code "... with --map FILE"}. */
    private static final Pattern OPTION_IN_STRING = Pattern.compile("\"[^\"]*(?<![\\w-])--[a-z][a-z-]+[^\"]*\"");

    /** Only {@code cli} knows the command line: the other layers' messages name no option (the CLI maps them). */
    @Test
    void onlyTheCliNamesOptions() throws IOException {
        List<String> violations = new ArrayList<>();
        for (Path file : sources()) {
            if (packageOf(file).equals("cli")) {
                continue;
            }
            int n = 0;
            for (String line : Files.readAllLines(file)) {
                n++;
                if (OPTION_IN_STRING.matcher(code(line)).find()) {
                    violations.add(file + ":" + n + ": " + line.strip());
                }
            }
        }
        assertEquals(List.of(), violations);
    }

    @Test
    void theRulesSeeWhatTheyCheck() {
        assertTrue(OPTION_IN_STRING.matcher("b.append(\"; edit and pass with --map FILE\");").find());
        assertFalse(OPTION_IN_STRING.matcher("PosixFilePermissions.fromString(\"rw-r--r--\");").find());
        assertEquals("import org.retarget.cli.UserError;", code("import org.retarget.cli.UserError;"));
        assertEquals("", code("     * {@link org.retarget.solve.Objective}"));
        assertEquals("int x = 1; ", code("int x = 1; // org.retarget.cli.X"));
        Matcher m = OURS.matcher("import org.retarget.analysis.plot.Camera;");
        assertTrue(m.find());
        assertEquals("analysis.plot", m.group(1));
        assertTrue(AWT.matcher("import java.awt.image.BufferedImage;").find());
        assertFalse(AWT.matcher("System.setProperty(\"java.awt.headless\", \"true\");").find());
    }

    private static List<Path> sources() throws IOException {
        try (Stream<Path> s = Files.walk(SOURCES)) {
            return s.filter(p -> p.toString().endsWith(".java") && !p.getFileName().toString().equals("package-info.java"))
                    .sorted().toList();
        }
    }

    private static String packageOf(Path file) {
        return SOURCES.relativize(file.getParent()).toString().replace(java.io.File.separatorChar, '.');
    }

    /** The line without a trailing {@code //} comment; empty for javadoc and block-comment lines. */
    static String code(String line) {
        String t = line.strip();
        if (t.startsWith("*") || t.startsWith("/*") || t.startsWith("//")) {
            return "";
        }
        int comment = line.indexOf("//");
        return comment >= 0 ? line.substring(0, comment) : line;
    }
}
