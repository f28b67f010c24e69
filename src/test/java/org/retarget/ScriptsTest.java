package org.retarget;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The shell scripts' handling of bad arguments, run as a user would run them. */
class ScriptsTest {
    @TempDir
    Path dir;

    private record Run(int exitCode, String out, String err) {
    }

    private static Run run(Map<String, String> env, Path workDir, String... command) throws Exception {
        ProcessBuilder pb = new ProcessBuilder(command).directory(workDir.toFile());
        pb.environment().putAll(env);
        Path errFile = Files.createTempFile("script", ".err");
        pb.redirectError(errFile.toFile());
        Process p = pb.start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        int code = p.waitFor();
        String err = Files.readString(errFile);
        Files.delete(errFile);
        return new Run(code, out, err);
    }

    private static String script(String name) {
        return Path.of("scripts", name).toAbsolutePath().toString();
    }

    /**
     * The JVM command line {@code scripts/retarget} runs for {@code args} (from {@code sh -x}'s trace),
     * with a stand-in jar so that nothing needs building.
     */
    private String launched(Map<String, String> env, String... args) throws Exception {
        Path build = Files.createDirectories(Path.of("target", "launcher-test"));
        Files.write(build.resolve("retarget-0.jar"), new byte[0]);
        List<String> command = new ArrayList<>(List.of("sh", "-x", script("retarget")));
        command.addAll(List.of(args));
        Map<String, String> all = new java.util.HashMap<>(env);
        all.put("BUILD_DIR", "target/launcher-test");
        Run r = run(all, Path.of("").toAbsolutePath(), command.toArray(String[]::new));
        return r.err().lines().filter(l -> l.startsWith("+ exec java")).findFirst().orElseThrow(() ->
                new AssertionError("no exec line in " + r.err()));
    }

    @Test
    void theLauncherRunsOneShortClipOnC1WithEarlyCompilesAndABatchOrALongClipOnBothTiers() throws Exception {
        String c1 = "-XX:TieredStopAtLevel=1";
        String early = "-XX:CompileCommand=CompileThresholdScaling,org.retarget.*::*,0.1";
        Path demo = Path.of("testdata/demo_contact.bvh").toAbsolutePath();
        String oneClip = launched(Map.of(), demo.toString(), "-o", dir.resolve("o.bvh").toString());
        assertTrue(oneClip.contains(c1), oneClip);
        // our methods' thresholds at a tenth, the JVM told not to print the command
        assertTrue(oneClip.indexOf("-XX:CompileCommand=quiet") >= 0
                && oneClip.indexOf("-XX:CompileCommand=quiet") < oneClip.indexOf(early), oneClip);
        assertFalse(launched(Map.of(), demo.toString(), "-d", dir.toString()).contains("CompileThresholdScaling"));
        Path longClip = dir.resolve("long.bvh");
        Files.writeString(longClip, "HIERARCHY\nROOT Hips\n{\n}\nMOTION\nFrames: 20000\r\nFrame Time: 0.01\n");
        assertFalse(launched(Map.of(), longClip.toString(), "-o", dir.resolve("o.bvh").toString()).contains(c1));
        assertFalse(launched(Map.of(), demo.toString(), "-d", dir.toString()).contains(c1));
        assertFalse(launched(Map.of(), demo.toString(), "--output-dir=" + dir).contains(c1));
        assertFalse(launched(Map.of(), dir.toString(), "-o", "x").contains(c1), "a folder among the inputs");
        // JAVA_OPTS comes after the launcher's choice, so it can restore both tiers
        String restored = launched(Map.of("JAVA_OPTS", "-XX:TieredStopAtLevel=4"), demo.toString(), "-o", "x");
        assertTrue(restored.indexOf(c1) < restored.indexOf("-XX:TieredStopAtLevel=4") && restored.contains(c1), restored);
        assertFalse(restored.contains("CompileCommand"), "the usual thresholds with the tiers JAVA_OPTS sets: " + restored);
        // C2's inlining of compiled methods bounded on every run, before JAVA_OPTS (which may change it)
        String inline = "-XX:InlineSmallCode=1000";
        String batch = launched(Map.of("JAVA_OPTS", "-XX:InlineSmallCode=2500"), demo.toString(), "-d", dir.toString());
        assertTrue(batch.contains(inline) && batch.indexOf(inline) < batch.indexOf("-XX:InlineSmallCode=2500"), batch);
        assertTrue(oneClip.contains(inline), oneClip);
    }

    @Test
    void theLauncherKeepsABatchsPerFileMethodsOnC1AndEachOfThemExists() throws Exception {
        Path demo = Path.of("testdata/demo_contact.bvh").toAbsolutePath();
        String batch = launched(Map.of(), demo.toString(), "-d", dir.toString());
        List<String> methods = new ArrayList<>();
        for (String option : batch.split(" ")) {
            if (option.startsWith("-XX:CompileCommand=MaxNodeLimit,")) {
                String[] f = option.substring("-XX:CompileCommand=MaxNodeLimit,".length()).split(",");
                assertEquals("10", f[1], option);
                methods.add(f[0]);
            }
        }
        assertTrue(methods.size() >= 10, batch);
        assertTrue(batch.indexOf("-XX:CompileCommand=quiet") < batch.indexOf("MaxNodeLimit"), batch);
        // a renamed method would silently keep C2: each pattern names a method of the code
        for (String m : methods) {
            String[] cm = m.split("::");
            boolean found = false;
            for (java.lang.reflect.Method x : Class.forName(cm[0]).getDeclaredMethods()) {
                found |= x.getName().equals(cm[1]);
            }
            assertTrue(found, m + " is not a method of the code");
        }
        String oneClip = launched(Map.of(), demo.toString(), "-o", dir.resolve("o.bvh").toString());
        assertFalse(oneClip.contains("MaxNodeLimit"), oneClip);
        Path longClip = dir.resolve("long.bvh");
        Files.writeString(longClip, "HIERARCHY\nROOT Hips\n{\n}\nMOTION\nFrames: 20000\r\nFrame Time: 0.01\n");
        assertFalse(launched(Map.of(), longClip.toString(), "-o", "x").contains("MaxNodeLimit"), "one long clip");
        String tiers = launched(Map.of("JAVA_OPTS", "-XX:TieredStopAtLevel=4"), demo.toString(), "-d", dir.toString());
        assertFalse(tiers.contains("MaxNodeLimit"), tiers);
        // on-stack compiles by C2 later in a batch only, and not when JAVA_OPTS sets the tiers
        String osr = "-XX:Tier4BackEdgeThreshold=400000";
        assertTrue(batch.contains(osr), batch);
        assertFalse(oneClip.contains(osr) || tiers.contains(osr), oneClip + "\n" + tiers);
    }

    @Test
    void fetchCmuRefusesBadFoldersAndIdsWithOneLine() throws Exception {
        Map<String, String> env = Map.of("CMU_BVH_BASE", dir.resolve("mirror").toUri().toString());
        Run option = run(env, dir, "sh", script("fetch-cmu"), "-d", "-x", "01_02");
        assertEquals(new Run(2, "", "fetch-cmu: -d needs a folder, got '-x' (an option?)\n"), option);
        Run newline = run(env, dir, "sh", script("fetch-cmu"), "01_02\nrm");
        assertEquals(2, newline.exitCode());
        assertEquals("fetch-cmu: '01_02\nrm': expected SUBJECT_TRIAL of up to 3 digits each, e.g. 143_35\n",
                newline.err());
        Run huge = run(env, dir, "sh", script("fetch-cmu"), "12345678901234567890_1");
        assertEquals(new Run(2, "", "fetch-cmu: '12345678901234567890_1': expected SUBJECT_TRIAL of up to 3 digits"
                + " each, e.g. 143_35\n"), huge);
        Files.writeString(dir.resolve("plain"), "x");
        Run underFile = run(env, dir, "sh", script("fetch-cmu"), "-d", "plain/sub", "01_02");
        assertEquals(new Run(4, "", "fetch-cmu: cannot create the folder plain/sub\n"), underFile);
    }

    @Test
    void fetchCmuFetchesAValidIdFromAMirror() throws Exception {
        Path mirror = Files.createDirectories(dir.resolve("mirror/data/001"));
        Files.writeString(mirror.resolve("01_02.bvh"), "HIERARCHY\nROOT Hips\n");
        Run ok = run(Map.of("CMU_BVH_BASE", dir.resolve("mirror").toUri().toString()), dir, "sh",
                script("fetch-cmu"), "-d", "got", "1_2");
        assertEquals(0, ok.exitCode(), ok.err());
        assertTrue(Files.readString(dir.resolve("got/01_02.bvh")).startsWith("HIERARCHY"));
    }

    @Test
    void benchListsTheBenchmarksForAnUnknownName() throws Exception {
        Run r = run(Map.of(), Path.of("").toAbsolutePath(), "sh", script("bench"), "NoSuch");
        assertEquals(2, r.exitCode());
        assertTrue(r.err().startsWith("scripts/bench: no benchmark 'NoSuch'; one of:\n"), r.err());
        assertTrue(r.err().contains("\n  BvhIo\n") && r.err().contains("\n  Stress\n"), r.err());
        assertFalse(r.err().contains("ClassNotFound"), r.err());
    }

    @Test
    void blenderImportSaysWhenThereIsNoBlender() throws Exception {
        Run r = run(Map.of("BLENDER", "no-such-blender"), dir, "sh", script("blender-import"), "x.bvh");
        assertEquals(new Run(4, "", "blender-import: no-such-blender not found (install Blender, or set"
                + " BLENDER=/path/to/blender)\n"), r);
    }

    /**
     * The shim's logic without Blender: an importer module that reads with open(path, 'rU'), as
     * Blender 3.4's io_anim_bvh does, fails on this Python (3.11+) and works once patched.
     */
    @Test
    void theRuShimMakesAnRuImporterReadOnPython311() throws Exception {
        List<String> python = List.of("python3", "-c", "import sys; print(sys.version_info >= (3, 11))");
        Run version;
        try {
            version = run(Map.of(), dir, python.toArray(new String[0]));
        } catch (IOException e) {
            version = new Run(127, "", e.getMessage());
        }
        assumeTrue(version.exitCode() == 0 && version.out().trim().equals("True"),
                "needs python3 >= 3.11 (where 'rU' fails): " + version);
        Path bvh = Files.writeString(dir.resolve("a.bvh"), "HIERARCHY\r\nROOT Hips\r\n");
        Files.writeString(dir.resolve("fake_importer.py"), """
                def read_bvh(path):
                    with open(path, 'rU') as f:
                        return f.read().split('\\n')[0]
                """);
        String program = String.join("\n",
                "import sys",
                "sys.path.insert(0, sys.argv[1]); sys.path.insert(0, sys.argv[2])",
                "import fake_importer, blender_compat",
                "try:",
                "    fake_importer.read_bvh(sys.argv[3]); print('unpatched read')",
                "except ValueError as e:",
                "    print('unpatched:', e)",
                "print('patched:', blender_compat.patch_open_ru(fake_importer))",
                "print(fake_importer.read_bvh(sys.argv[3]))");
        List<String> command = new ArrayList<>(List.of("python3", "-c", program, dir.toString(),
                Path.of("scripts/compat").toAbsolutePath().toString(), bvh.toString()));
        Run r = run(Map.of(), dir, command.toArray(new String[0]));
        assertEquals(0, r.exitCode(), r.err());
        assertEquals("unpatched: invalid mode: 'rU'\npatched: True\nHIERARCHY\n", r.out());
    }
}
