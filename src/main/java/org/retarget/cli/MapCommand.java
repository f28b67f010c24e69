package org.retarget.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import org.retarget.files.AtomicFile;
import org.retarget.skeleton.Correspondence;
import org.retarget.skeleton.Skeleton;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code retarget map CLIP.bvh CHARACTER.bvh}: the joint correspondence a cross-rig retarget uses. */
@Command(name = "map", header = "Prints the joint correspondence from a clip to another character, to edit.", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        usageHelpWidth = 100,
        description = "Prints which joint of the clip each joint and End Site of the character stands for: one line"
            + " CHARACTER_JOINT<TAB>CLIP_JOINT ('-' where unmapped), each after a '#' line saying how it was decided"
            + " (same tree, landmark found from names and tree, chain matched by arc length, finger, name). Edit a"
            + " copy and pass it to a retarget with --map FILE.",
        footerHeading = "%nExamples:%n",
        footer = {"  retarget map walk.bvh my_character.bvh",
            "  retarget map walk.bvh my_character.bvh -o map.tsv   (edit map.tsv, then:)",
            "  retarget walk.bvh --target-skeleton my_character.bvh --map map.tsv -o walk_on_character.bvh"})
public final class MapCommand implements Callable<Integer> {

    @Parameters(index = "0", paramLabel = "CLIP.bvh", description = "The motion's file (its skeleton is read), e.g. walk.bvh.")
    Path clip;

    @Parameters(index = "1", paramLabel = "CHARACTER.bvh",
            description = "The character's file (a hierarchy; MOTION optional), e.g. my_character.bvh.")
    Path character;

    @Option(names = {"-o", "--output"}, paramLabel = "MAP.tsv",
            description = "Write the map to this file instead of standard output (atomically). e.g. -o map.tsv")
    Path output;

    @Option(names = "--map", paramLabel = "MAP.tsv",
            description = "Check an edited map instead of deciding one: print it back with its reasons. e.g. --map map.tsv")
    Path map;

    @CommandLine.Mixin
    VerboseOption verbose;

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        if (output != null) {
            Outputs.checkOutput("--output", output, map == null ? List.of(clip, character)
                    : List.of(clip, character, map));
        }
        Skeleton source = Inputs.readSkeleton(clip);
        Skeleton target = Inputs.readSkeleton(character);
        Correspondence c = RetargetCommand.correspondence(source, target, map, "retarget map", false, null);
        String text = c.format(clip.toString(), character.toString(), "edit and pass with --map FILE");
        if (output == null) {
            PrintWriter out = spec.commandLine().getOut();
            out.print(text);
            out.flush();
        } else {
            AtomicFile.writeText(output, w -> w.write(text));
        }
        List<String> missing = c.unmappedCore();
        if (!missing.isEmpty()) {
            PrintWriter err = spec.commandLine().getErr();
            err.println("retarget: warning: no clip joint for the character's " + String.join(", ", missing)
                    + "; a retarget needs them: fill them in and pass the file with --map");
            err.flush();
        }
        return ExitCode.OK.code();
    }
}
