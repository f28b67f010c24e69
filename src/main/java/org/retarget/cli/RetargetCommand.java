package org.retarget.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.nio.ByteBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.StandardCharsets;
import java.nio.file.AccessDeniedException;
import java.nio.file.DirectoryNotEmptyException;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.NotDirectoryException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Locale;
import java.util.concurrent.Callable;
import java.util.concurrent.atomic.AtomicBoolean;
import org.retarget.bvh.BvhFile;
import org.retarget.bvh.BvhFormatException;
import org.retarget.bvh.BvhWriter;
import org.retarget.pipeline.AngleTransfer;
import org.retarget.pipeline.Progress;
import org.retarget.pipeline.Retargeted;
import org.retarget.pipeline.Retargeter;
import org.retarget.pipeline.RootTranslation;
import org.retarget.skeleton.Correspondence;
import org.retarget.skeleton.MapFormatException;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.MorphologyException;
import org.retarget.skeleton.MorphologySpec;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code retarget IN.bvh -o OUT.bvh}: adapts a motion to a changed morphology. */
@Command(name = "retarget", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        sortOptions = false, usageHelpWidth = 100,
        subcommands = {MapCommand.class, InspectCommand.class, RepresentCommand.class, RenderCommand.class, ContactsCommand.class, StatsCommand.class,
            CheckCommand.class, ViewCommand.class, HelpCommand.class},
        synopsisSubcommandLabel = "[COMMAND]",
        customSynopsis = {"retarget IN.bvh -o OUT.bvh [--scale NAME=FACTOR]... [--method dgp|transfer] [options]",
            "       retarget IN.bvh --target-skeleton CHARACTER.bvh [--map MAP.tsv] -o OUT.bvh [options]",
            "       retarget IN... -d OUTDIR [--jobs N] [--skip-existing] [--shard I/N] [options]",
            "       retarget COMMAND [options]   (see Commands below; retarget help COMMAND)"},
        description = {"Adapts a BVH motion to a character of another morphology, keeping contacts (Hengeveld &",
            "Mucherino, WCO 2021). dgp's solver options: retarget help dgp; all options: docs/usage.md.", ""},
        footerHeading = "%nExamples:%n",
        footer = {"  retarget walk.bvh --scale shoulders=0.7 -o walk_short_clavicles.bvh",
            "  retarget walk.bvh --target-skeleton my_character.bvh -o walk_on_character.bvh",
            "  retarget ../mocap/cmu -d out/cmu_short --scale shoulders=0.7 --jobs 2 --skip-existing"},
        exitCodeListHeading = "%nExit codes:%n")
public final class RetargetCommand implements Callable<Integer> {

    /** Width of the option-name column of the main help. */
    static final int LONG_OPTIONS_WIDTH = 26;

    /** The retargeting methods of {@code --method}. */
    enum Method {
        TRANSFER, DGP;

        @Override
        public String toString() {
            return name().toLowerCase(Locale.ROOT);
        }
    }

    @Parameters(paramLabel = "IN.bvh", arity = "0..*",
            description = "The motion (with -d: files and folders), e.g. walk.bvh.")
    List<Path> inputs = new ArrayList<>();

    @Option(names = {"-o", "--output"}, paramLabel = "OUT.bvh",
            description = "The output file, written atomically. e.g. -o out/walk.bvh")
    Path output;

    @Option(names = {"-d", "--output-dir"}, paramLabel = "OUTDIR",
            description = "Batch: every IN into OUTDIR, plus summary.csv/.json. e.g. -d out")
    Path outputDir;

    @Option(names = "--jobs", paramLabel = "N",
            description = "Batch: files in parallel (default: the cores). e.g. --jobs 2")
    Integer jobs;

    @Option(names = "--skip-existing",
            description = "Batch: skip files whose output exists (resumes a run).")
    boolean skipExisting;

    @Option(names = "--shard", paramLabel = "I/N",
            description = "Batch: only shard I of N of the sorted files. e.g. --shard 2/8")
    String shard;

    @Option(names = "--method", paramLabel = "METHOD", defaultValue = "dgp",
            converter = MethodConverter.class,
            description = "dgp (default) or transfer (the angles as they are). e.g. --method transfer")
    Method method;

    @Option(names = "--scale", paramLabel = "SPEC",
            description = "Edit NAME=FACTOR, repeatable; NAME: a joint, a glob or a group (retarget inspect lists them). e.g. --scale shoulders=0.7")
    List<String> scales = new ArrayList<>();

    @Option(names = "--target-skeleton", paramLabel = "CHAR.bvh",
            description = "Onto another character's rig. e.g. --target-skeleton hero.bvh")
    Path targetSkeleton;

    @Option(names = "--map", paramLabel = "MAP.tsv",
            description = "The joint matching (see retarget map). e.g. --map map.tsv")
    Path mapFile;

    @Option(names = "--root-translation", paramLabel = "MODE",
            converter = RootTranslationConverter.class,
            description = "copy (one rig) or scale by the hip heights (across rigs). e.g. --root-translation scale")
    RootTranslation rootTranslation;

    @Option(names = "--up-axis", paramLabel = "AXIS", defaultValue = "y", converter = AxisConverter.class,
            description = "The clip's up axis: x, y or z (default: y). e.g. --up-axis z")
    int upAxis;

    @Option(names = "--target-up-axis", paramLabel = "AXIS", defaultValue = "y", converter = AxisConverter.class,
            description = "The character's up axis (default: y). e.g. --target-up-axis z")
    int targetUpAxis;

    @Option(names = "--decimals", paramLabel = "N",
            description = "Decimals written, 0-" + BvhWriter.MAX_DECIMALS + " (default: as read). e.g. --decimals 4")
    Integer decimals;

    @Mixin
    PositionChannelsOption positionChannels;

    @Mixin
    DgpOptions dgpOptions;

    @Option(names = "--verbose", description = "Print stack traces of errors and details of the run.")
    boolean verbose;

    @Mixin
    QuietOption quietOption;

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    /**
     * Whether stderr is a terminal ({@link #stderrIsTerminal}): set by {@link #main} only, so tests never see
     * progress bars; read by {@link ConsoleProgress}, the one place that decides.
     */
    boolean terminal;

    private Skeleton otherSkeleton;
    private final AtomicBoolean warnedUnusedAcrossRigs = new AtomicBoolean();

    @Override
    public Integer call() throws IOException {
        if (decimals != null) {
            Arguments.between("--decimals", decimals, 0, BvhWriter.MAX_DECIMALS);
        }
        List<MorphologySpec> specs = parseScales(scales);
        if (inputs.isEmpty()) {
            throw new UserError(ExitCode.USAGE, "missing IN.bvh (see retarget --help)");
        }
        if (output != null && outputDir != null) {
            throw new UserError(ExitCode.USAGE, "-o and -d are exclusive: -o OUT.bvh for one file, -d OUTDIR for a batch");
        }
        List<String> unused = method == Method.TRANSFER ? dgpOptionsGiven() : List.of();
        if (!unused.isEmpty()) {
            throw new UserError(ExitCode.USAGE, String.join(", ", unused) + (unused.size() == 1 ? " is" : " are")
                    + " for --method dgp; --method transfer does not use " + (unused.size() == 1 ? "it" : "them"));
        }
        if (outputDir != null) {
            return BatchRun.run(this, specs);
        }
        if (mapFile != null && targetSkeleton == null) {
            throw new UserError(ExitCode.USAGE, "--map needs --target-skeleton CHARACTER.bvh");
        }
        if (jobs != null || skipExisting || shard != null) {
            throw new UserError(ExitCode.USAGE, "--jobs, --skip-existing and --shard need -d OUTDIR");
        }
        if (output == null) {
            throw new UserError(ExitCode.USAGE, "missing -o OUT.bvh or -d OUTDIR (see retarget --help)");
        }
        if (inputs.size() > 1) {
            throw new UserError(ExitCode.USAGE, "-o takes exactly one input, got " + inputs.size());
        }
        Path input = inputs.get(0);
        Retargeter retargeter = retargeter();
        List<Path> read = new ArrayList<>(List.of(input));
        if (targetSkeleton != null) {
            read.add(targetSkeleton);
        }
        if (mapFile != null) {
            read.add(mapFile);
        }
        Outputs.checkOutput("--output", output, read);
        BvhFile file = Inputs.read(input, positionChannels.reading, spec.commandLine().getErr());
        warnIfNoEdit(specs);
        Motion source = file.motion();
        warnIfUpAxisDoubtful(input, source, spec.commandLine().getErr());
        Morphology morphology = morphology(source, specs);
        Retargeted result;
        try {
            result = retargeter.retarget(source, morphology);
        } catch (RootTranslation.NoHipHeight e) {
            throw new UserError(ExitCode.USAGE, input + ": " + noHipHeight(e), e);
        } catch (MorphologyException e) {
            throw new UserError(ExitCode.USAGE, input + ": " + e.getMessage(), e);
        }
        Outputs.writeBvh(output, result.motion(), file, decimals, positionChannels.reading,
                spec.commandLine().getErr());
        if (!quietOption.quiet) {
            spec.commandLine().getErr().printf("retarget: wrote %s (%d frames, method %s)%n", output,
                    result.motion().frameCount(), method);
        }
        return ExitCode.OK.code();
    }

    /**
     * With {@code --root-translation scale}, a warning when the clip does not stand along
     * {@code --up-axis} in its own poses (so the rest poses' ratio is used) and the rest pose's hip
     * height along it is under a fifth of the skeleton's height: the root would be scaled by the
     * ratio of two meaningless numbers (a y-up file read with {@code --up-axis z}, a lying clip).
     */
    void warnIfUpAxisDoubtful(Path file, Motion motion, PrintWriter err) {
        Skeleton s = motion.skeleton();
        if (rootTranslation != RootTranslation.SCALE || !(s.height() > 0)) {
            return;
        }
        int joint = RootTranslation.translatedJoint(s, motion.values(), motion.frameCount());
        double here = RootTranslation.hipHeight(s, upAxis, joint);
        if (here > 0 && here < 0.2 * s.height() && !RootTranslation.standsInPoses(motion, upAxis, joint)) { // (not above at all: the scaling fails saying so)
            int other = RootTranslation.standingAxis(s, upAxis, joint);
            synchronized (err) {
                err.printf(Locale.ROOT, "retarget: warning: %s: the rest pose's hip height (%s) along %c is %.3g, %.1f %%"
                        + " of the skeleton's height, so --root-translation scale uses a doubtful ratio: %s%n", file,
                        s.name(joint), "xyz".charAt(upAxis), here, 100 * here / s.height(),
                        other >= 0 ? String.format(Locale.ROOT, "the rest pose stands along %c (%.3g): check --up-axis %c",
                                "xyz".charAt(other), RootTranslation.hipHeight(s, other, joint), "xyz".charAt(other))
                                : "the rest pose stands along no axis (it lies, as in LaFAN1 or Rokoko files): keep"
                                + " --root-translation copy");
                err.flush();
            }
        }
    }

    /** Unless quiet, a warning when no option changes the morphology: the output would be a rewritten copy. */
    void warnIfNoEdit(List<MorphologySpec> specs) {
        if (specs.isEmpty() && targetSkeleton == null && !quietOption.quiet) {
            spec.commandLine().getErr().println("retarget: warning: no --scale or --target-skeleton: the output is the"
                    + " input's motion on its own skeleton (a rewritten copy)");
            spec.commandLine().getErr().flush();
        }
    }

    /** The options of {@link DgpOptions} given on the command line, by their longest names. */
    List<String> dgpOptionsGiven() {
        CommandLine.Model.CommandSpec dgp = spec.mixins().get("dgpOptions");
        List<String> names = dgp.options().stream().map(CommandLine.Model.OptionSpec::longestName).toList();
        return spec.commandLine().getParseResult().matchedOptions().stream()
                .map(CommandLine.Model.OptionSpec::longestName).filter(names::contains).distinct().toList();
    }

    /** What {@link RootTranslation.NoHipHeight} means on the command line. */
    static String noHipHeight(RootTranslation.NoHipHeight e) {
        return "--root-translation scale: " + e.getMessage() + (e.standingAxis() >= 0
                ? "; the rest pose stands along " + "xyz".charAt(e.standingAxis()) + ": try --up-axis "
                        + "xyz".charAt(e.standingAxis())
                : "; the rest pose stands along no axis: use --root-translation copy");
    }

    /** The method chosen by {@code --method}, configured by the options. */
    Retargeter retargeter() {
        return retargeter(quietOption.quiet, Runtime.getRuntime().availableProcessors());
    }

    /**
     * The method; {@code quietRun} silences per-run reports (a batch prints its own summary);
     * {@code runThreads} the threads one run may use (a batch: the cores over the jobs).
     */
    Retargeter retargeter(boolean quietRun, int runThreads) {
        AngleTransfer transfer = AngleTransfer.of(rootTranslation == null ? RootTranslation.COPY : rootTranslation, upAxis)
                .acrossRigs(rootTranslation == null ? RootTranslation.SCALE : rootTranslation, targetUpAxis);
        return switch (method) {
            case TRANSFER -> transfer;
            case DGP -> dgpOptions.retargeter(transfer, quietRun ? Progress.NONE : ConsoleProgress.of(spec, false),
                    quietRun ? null : spec.commandLine().getErr(), runThreads);
        };
    }

    /**
     * The target morphology: {@code --target-skeleton} first (the same tree: its offsets; another rig:
     * the character, along the automatic or {@code --map} correspondence), then every {@code --scale}
     * in order, on the target's bones, but for {@link RootTranslation#unscalableBone} of the clip, which
     * keeps its OFFSET from before the edits (scaling it would change no pose); a {@code --scale} whose
     * one bone it is is refused, like a name that resolves to no bone.
     */
    Morphology morphology(Motion source, List<MorphologySpec> specs) {
        Skeleton skeleton = source.skeleton();
        Morphology m = Morphology.identity(skeleton);
        if (targetSkeleton != null) {
            Skeleton other = otherSkeleton();
            if (skeleton.sameTopology(other)) {
                try {
                    m = m.withOffsetsOf(other, targetSkeleton.toString());
                } catch (MorphologyException e) {
                    throw new UserError(ExitCode.USAGE, "--target-skeleton: " + e.getMessage(), e);
                }
            } else {
                Correspondence map = correspondence(skeleton, other, mapFile, "--target-skeleton " + targetSkeleton,
                        true, quietOption.quiet ? null : spec.commandLine().getErr());
                try {
                    m = Morphology.onto(map);
                } catch (MorphologyException e) {
                    // too few joints matched: say how to give the matching
                    String fix = map.mappedCount() < 2 ? " Write the correspondence with 'retarget map CLIP.bvh"
                            + " CHARACTER.bvh -o map.tsv' and pass --map" : "";
                    throw new UserError(ExitCode.USAGE, "--target-skeleton " + targetSkeleton + ": " + e.getMessage()
                            + fix, e);
                }
                warnIfUnusedAcrossRigs();
            }
        }
        int unscalable = m.acrossRigs() ? -1
                : RootTranslation.unscalableBone(skeleton, RootTranslation.translatedJoint(source));
        Morphology unscaled = m;
        for (MorphologySpec s : specs) {
            try {
                if (unscalable >= 0 && m.bones(s.name()).equals(List.of(unscalable))) {
                    String joint = skeleton.name(unscalable);
                    throw new UserError(ExitCode.USAGE, "--scale " + s + ": its one bone "
                            + skeleton.name(skeleton.parent(unscalable)) + "→" + joint + " changes nothing: " + joint
                            + " is placed by its position channels, the clip's translation (--root-translation scale"
                            + " scales that)");
                }
                m = m.scaled(List.of(s));
            } catch (MorphologyException e) {
                throw new UserError(ExitCode.USAGE, "--scale " + s + ": " + e.getMessage(), e);
            }
        }
        return unscalable >= 0 ? m.withBoneOf(unscaled, unscalable) : m;
    }

    /** The dgp options that act on one skeleton tree only (onto another rig dgp has none of these terms or floors). */
    private static final List<String> ONE_TREE_OPTIONS = List.of("--contact-weight", "--posture-weight", "--edit-reach",
            "--clip-floor", "--transfer-twist");

    /**
     * Unless quiet, once per run: a warning that the {@link #ONE_TREE_OPTIONS} given do nothing onto
     * another rig.
     */
    void warnIfUnusedAcrossRigs() {
        List<String> unused = method == Method.DGP ? dgpOptionsGiven().stream().filter(ONE_TREE_OPTIONS::contains).toList()
                : List.of();
        if (!unused.isEmpty() && !quietOption.quiet && !warnedUnusedAcrossRigs.getAndSet(true)) {
            PrintWriter err = spec.commandLine().getErr();
            synchronized (err) {
                String listed = unused.size() == 1 ? unused.get(0)
                        : String.join(", ", unused.subList(0, unused.size() - 1)) + " and " + unused.get(unused.size() - 1);
                err.println("retarget: warning: " + listed + " do" + (unused.size() == 1 ? "es" : "")
                        + " nothing onto another rig (--target-skeleton " + targetSkeleton
                        + "): dgp uses them on one skeleton tree only");
                err.flush();
            }
        }
    }

    /** The skeleton of {@code --target-skeleton}, read once. */
    synchronized Skeleton otherSkeleton() {
        if (otherSkeleton == null) {
            otherSkeleton = Inputs.readSkeleton(targetSkeleton);
        }
        return otherSkeleton;
    }

    /**
     * The correspondence from {@code source} to {@code target}: automatic, or read from
     * {@code mapFile} (errors as {@code FILE:LINE: expected …}, exit code 3). With {@code requireCore}
     * an automatic one that leaves a core joint of the target unmapped fails (exit code 2) naming the
     * joints and the fix; a map file that does gets a warning on {@code warnings} (if not null).
     */
    static Correspondence correspondence(Skeleton source, Skeleton target, Path mapFile, String context,
            boolean requireCore, PrintWriter warnings) {
        if (mapFile == null) {
            Correspondence c = Correspondence.automatic(source, target);
            List<String> missing = c.unmappedCore();
            if (!missing.isEmpty() && requireCore) {
                throw new UserError(ExitCode.USAGE, context + ": no joint of the clip was found for the character's "
                        + String.join(", ", missing) + "; write the correspondence with 'retarget map CLIP.bvh"
                        + " CHARACTER.bvh -o map.tsv', fill in the clip joints, and pass --map map.tsv");
            }
            return c;
        }
        String text;
        try {
            if (!Files.exists(mapFile)) {
                throw new UserError(ExitCode.IO_ERROR, mapFile + ": no such file");
            }
            byte[] bytes = Files.readAllBytes(mapFile);
            try {
                text = StandardCharsets.UTF_8.newDecoder()
                        .decode(ByteBuffer.wrap(bytes)).toString();
            } catch (CharacterCodingException notUtf8) {
                // as the BVH reader does: names that are not UTF-8 are read as ISO-8859-1
                text = new String(bytes, StandardCharsets.ISO_8859_1);
            }
        } catch (IOException e) {
            throw new UserError(ExitCode.IO_ERROR, describe(e), e);
        }
        Correspondence c;
        try {
            c = Correspondence.parse(text, mapFile.toString(), source, target);
        } catch (MapFormatException e) {
            throw new UserError(ExitCode.BAD_INPUT, e.getMessage(), e);
        }
        List<String> missing = c.unmappedCore();
        if (!missing.isEmpty() && warnings != null) {
            synchronized (warnings) {
                warnings.println("retarget: warning: " + mapFile + " maps no clip joint to the character's "
                        + String.join(", ", missing) + ": they keep their rest pose relative to their parent");
                warnings.flush();
            }
        }
        return c;
    }

    static List<MorphologySpec> parseScales(List<String> texts) {
        List<MorphologySpec> specs = new ArrayList<>();
        for (String text : texts) {
            try {
                specs.add(MorphologySpec.parse(text));
            } catch (MorphologyException e) {
                throw new UserError(ExitCode.USAGE, "--scale: " + e.getMessage(), e);
            }
        }
        return specs;
    }

    /** Builds the command line with its subcommands and error handling; used by main and tests. */
    public static CommandLine commandLine() {
        CommandLine cl = new CommandLine(new RetargetCommand());
        Map<String, String> codes = new LinkedHashMap<>();
        for (ExitCode c : ExitCode.values()) {
            codes.put(Integer.toString(c.code()), c.meaning());
        }
        // long option names and their labels in one column (--target-skeleton=CHARACTER.bvh wraps)
        cl.getCommandSpec().usageMessage().exitCodeList(codes).longOptionsMaxWidth(LONG_OPTIONS_WIDTH);
        for (CommandLine sub : cl.getSubcommands().values()) {
            sub.getCommandSpec().usageMessage().exitCodeListHeading("%nExit codes:%n").exitCodeList(codes);
        }
        cl.setCaseInsensitiveEnumValuesAllowed(true);
        cl.setParameterExceptionHandler((ex, args) -> {
            CommandLine c = ex.getCommandLine();
            PrintWriter err = c.getErr();
            String message = ex.getMessage();
            if (ex instanceof CommandLine.UnmatchedArgumentException u && !u.getSuggestions().isEmpty()) {
                message += " (did you mean " + String.join(" or ", u.getSuggestions()) + "?)";
            }
            err.println("retarget: " + message.replace(System.lineSeparator(), " ").strip());
            err.flush();
            return ExitCode.USAGE.code();
        });
        cl.setExecutionExceptionHandler((ex, commandLine, parseResult) -> {
            boolean verbose = matched(parseResult, "--verbose");
            PrintWriter err = commandLine.getErr();
            ExitCode code;
            String message;
            if (ex instanceof UserError u) {
                code = u.exitCode();
                message = u.getMessage();
            } else if (ex instanceof BvhFormatException b) {
                code = ExitCode.BAD_INPUT;
                message = b.getMessage();
            } else if (ex instanceof MorphologyException m) {
                code = ExitCode.USAGE;
                message = m.getMessage();
            } else if (ex instanceof IOException io) {
                code = ExitCode.IO_ERROR;
                message = describe(io);
            } else if (ex instanceof UncheckedIOException u) {
                code = ExitCode.IO_ERROR;
                message = describe(u.getCause());
            } else {
                code = ExitCode.FAILED;
                message = "internal error: " + ex + (verbose ? ""
                        : " (a bug: please run again with --verbose and report the stack trace)");
            }
            err.println("retarget: " + message);
            if (verbose) {
                ex.printStackTrace(err);
            }
            err.flush();
            return code.code();
        });
        return cl;
    }

    /**
     * One line for an I/O failure. The JDK's file-system exceptions carry the path and often no
     * reason ({@code NoSuchFileException: /a/b}); the reason is then named after the exception type.
     */
    static String describe(IOException e) {
        if (e instanceof FileSystemException f) {
            String reason = f.getReason();
            if (reason == null) {
                reason = e instanceof NoSuchFileException ? "no such file or folder"
                        : e instanceof AccessDeniedException ? "permission denied"
                        : e instanceof FileAlreadyExistsException ? "exists and is not a folder"
                        : e instanceof NotDirectoryException ? "not a folder"
                        : e instanceof DirectoryNotEmptyException ? "folder not empty"
                        : "cannot be read or written";
            }
            return (f.getFile() == null ? "" : f.getFile() + (f.getOtherFile() == null ? "" : " -> " + f.getOtherFile())
                    + ": ") + reason;
        }
        return e.getMessage() == null ? e.toString() : e.getMessage().replace(System.lineSeparator(), " ");
    }

    private static boolean matched(CommandLine.ParseResult result, String option) {
        for (CommandLine.ParseResult r = result; r != null; r = r.subcommand()) {
            if (r.hasMatchedOption(option)) {
                return true;
            }
        }
        return false;
    }

    /**
     * Whether standard error is a terminal: on Linux from what file descriptor 2 points to, elsewhere
     * (Java 17 has no direct test) whether the JVM has a console.
     */
    static boolean stderrIsTerminal() {
        try {
            String target = Files.readSymbolicLink(Path.of("/proc/self/fd/2")).toString();
            return target.startsWith("/dev/pts/") || target.startsWith("/dev/tty");
        } catch (IOException | UnsupportedOperationException | SecurityException e) {
            return System.console() != null;
        }
    }

    public static void main(String[] args) {
        System.setProperty("java.awt.headless", "true");
        CommandLine cl = commandLine();
        // UTF-8 whatever the locale: under LANG=C Java 17 would print '?' for the →, –, ζ of the output
        cl.setOut(new PrintWriter(new java.io.OutputStreamWriter(System.out, java.nio.charset.StandardCharsets.UTF_8),
                true));
        cl.setErr(new PrintWriter(new java.io.OutputStreamWriter(System.err, java.nio.charset.StandardCharsets.UTF_8),
                true));
        ((RetargetCommand) cl.getCommand()).terminal = stderrIsTerminal();
        System.exit(execute(cl, args));
    }

    /**
     * Runs {@code cl}; running out of memory (an {@link Error}, which picocli's handler never sees)
     * is one line with what to do about it instead of a JVM stack trace.
     */
    static int execute(CommandLine cl, String... args) {
        try {
            return cl.execute(args);
        } catch (OutOfMemoryError e) {
            PrintWriter err = cl.getErr();
            err.println("retarget: out of memory (" + e.getMessage() + "); give Java more, e.g."
                    + " JAVA_OPTS=-Xmx4g scripts/retarget ..., or use fewer --jobs");
            err.flush();
            return ExitCode.FAILED.code();
        }
    }

    /** {@code transfer} or {@code dgp}, case-insensitively. */
    static final class MethodConverter implements CommandLine.ITypeConverter<Method> {
        @Override
        public Method convert(String value) {
            return DgpOptions.parse(Method.class, value, "transfer or dgp");
        }
    }

    /** {@code copy} or {@code scale}, case-insensitively. */
    static final class RootTranslationConverter implements CommandLine.ITypeConverter<RootTranslation> {
        @Override
        public RootTranslation convert(String value) {
            return DgpOptions.parse(RootTranslation.class, value, "copy or scale");
        }
    }

    /** {@code x}, {@code y} or {@code z} to 0, 1, 2. */
    static final class AxisConverter implements CommandLine.ITypeConverter<Integer> {
        @Override
        public Integer convert(String value) {
            int axis = "xyz".indexOf(value.toLowerCase(Locale.ROOT));
            if (value.length() != 1 || axis < 0) {
                throw new CommandLine.TypeConversionException("expected x, y or z, was '" + value + "'");
            }
            return axis;
        }
    }
}
