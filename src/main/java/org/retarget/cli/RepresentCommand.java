package org.retarget.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.retarget.bvh.BvhFile;
import org.retarget.files.AtomicFile;
import org.retarget.represent.AncestorChains;
import org.retarget.represent.AncestorRule;
import org.retarget.represent.BoneLengths;
import org.retarget.represent.DegreesOfFreedom;
import org.retarget.represent.MixedRepresentation;
import org.retarget.represent.RepresentationCsv;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code retarget represent IN.bvh -o OUT.csv}: writes the mixed Euler / vector–torsion representation ρ′. */
@Command(name = "represent", header = "Writes the mixed representation rho' of a motion (Section III of the paper) as CSV.", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        sortOptions = false, usageHelpWidth = 100,
        description = {"Writes the mixed representation rho' of a motion (Section III of the paper) as CSV "
            + "frame,joint,representation,v1,v2,v3: a row per frame (from 0) and vertex (joints and End Sites).",
            "  euler: v1..v3 the rotation channels in the joint's channel order, degrees (empty cells where it "
            + "has fewer than 3), for the vertices with fewer than three ancestors (the set R);",
            "  position: the position channels of a vertex in R that has them (the root's global placement);",
            "  vector-torsion: v1 = zeta in [0,180], v2 = omega in [0,360), degrees, v3 empty, for all others.", ""},
        footerHeading = "%nExample:%n",
        footer = {"  retarget represent walk.bvh -o walk_rho.csv"})
public final class RepresentCommand implements Callable<Integer> {

    @Parameters(index = "0", paramLabel = "IN.bvh", description = "The motion.")
    Path input;

    @Option(names = {"-o", "--output"}, paramLabel = "OUT.csv", required = true,
            description = "Where to write the CSV (written to a temporary file, then moved). e.g. -o out/walk_rho.csv")
    Path output;

    @Option(names = "--ancestors", paramLabel = "RULE", defaultValue = "skip-zero-length",
            description = {"skip-zero-length: ancestors walk past zero-length bones (default);",
                "literal: the tree parents, coincident or not (angles may be undefined: written as 0).",
                "e.g. --ancestors literal"})
    String ancestors;

    @Option(names = "--no-end-sites", description = "Leave the End Site rows out.")
    boolean noEndSites;

    @Option(names = "--decimals", paramLabel = "N", defaultValue = "9",
            description = "Decimal places of the values, 0 to 17 (default: ${DEFAULT-VALUE}). e.g. --decimals 6")
    int decimals;

    @Mixin
    PositionChannelsOption positionChannels;

    @Mixin
    VerboseOption verbose;

    @Mixin
    QuietOption quietOption;

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        AncestorRule rule = parseRule(ancestors);
        Arguments.between("--decimals", decimals, 0, 17);
        Outputs.checkOutput("--output", output, List.of(input));
        PrintWriter err = spec.commandLine().getErr();
        BvhFile file = Inputs.read(input, positionChannels.reading, err);
        Motion motion = file.motion();
        MixedRepresentation rep = MixedRepresentation.of(motion, rule);
        java.util.Optional<String> problem = BoneLengths.of(motion).problemOutside(rep.chains());
        if (problem.isPresent()) {
            err.println("retarget: warning: " + input + ": " + problem.get()
                    + "; rho' assumes constant bone lengths and will not rebuild these positions exactly");
        }
        int undefined = undefinedVertices(rep.chains());
        if (undefined > 0) {
            err.println("retarget: warning: " + undefined + " vertices have coincident ancestors under --ancestors "
                    + rule + "; their angles are written as 0 and do not determine positions");
        }
        long[] rows = new long[1];
        AtomicFile.writeText(output, out -> rows[0] = RepresentationCsv.withDecimals(decimals)
                .write(rep, !noEndSites, out));
        if (!quietOption.quiet) {
            err.printf("retarget: wrote %s (%d frames, %d rows; %d of %d vertices in R)%n", output,
                    rep.frameCount(), rows[0], rep.chains().sizeOfR(), rep.skeleton().vertexCount());
        }
        return ExitCode.OK.code();
    }

    /** The degree-of-freedom lines of {@code retarget inspect}: x, ρ and ρ′ under both ancestor readings. */
    static void printDegreesOfFreedom(PrintWriter out, Skeleton skeleton) {
        DegreesOfFreedom skip = DegreesOfFreedom.of(skeleton, AncestorRule.SKIP_ZERO_LENGTH);
        DegreesOfFreedom literal = DegreesOfFreedom.of(skeleton, AncestorRule.LITERAL);
        out.println();
        out.printf(Locale.ROOT, "degrees of freedom, counted as the paper does (|V| = %d joints + the fictive root v0;"
                + " End Sites not counted):%n", skip.joints());
        out.printf(Locale.ROOT, "  %-34s %4d = 3|V|%n", "x (positions)", skip.x());
        out.printf(Locale.ROOT, "  %-34s %4d = 3(|V| - 1)%n", "rho (Euler angles)", skip.rho());
        for (DegreesOfFreedom d : new DegreesOfFreedom[] {skip, literal}) {
            out.printf(Locale.ROOT, "  %-34s %4d = 3(|R| - 1) + 2(|V| - |R|), R = %d joints + v0;"
                    + " %d if v0 counts as an ancestor%n", "rho' --ancestors " + d.rule(), d.rhoPrime(), d.jointsInR(),
                    d.rhoPrimeWithRootAncestor());
        }
        out.printf(Locale.ROOT, "  rho' on every vertex of G (End Sites too, as 'retarget represent' writes it): %d%n",
                skip.rhoPrimeAllVertices());
    }

    /** The rule named on the command line, or a usage error naming the accepted values. */
    static AncestorRule parseRule(String name) {
        try {
            return AncestorRule.fromOptionName(name);
        } catch (IllegalArgumentException e) {
            throw new UserError(ExitCode.USAGE, "--ancestors: " + e.getMessage());
        }
    }

    private static int undefinedVertices(AncestorChains chains) {
        Skeleton s = chains.skeleton();
        int count = 0;
        for (int v = 0; v < s.vertexCount(); v++) {
            if (!chains.inR(v) && !chains.zeroLength(v) && !chains.anglesDefined(v)) {
                count++;
            }
        }
        return count;
    }
}
