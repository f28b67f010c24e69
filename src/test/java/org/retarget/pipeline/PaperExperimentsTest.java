package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.retarget.analysis.ContactOptions;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.SharedBvhData;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.MorphologySpec;
import org.retarget.skeleton.Motion;

/**
 * The paper's experiments as checks, on the first 400 frames of each clip to stay fast (the full
 * clips are in scripts/experiments): the residual of dgp below transfer's and the mean joint
 * acceleration of the output within 1.25× of the source's, at the default settings.
 */
class PaperExperimentsTest {

    @Test
    void theDemoClipsContactsAreKeptWhereTransferLosesThem() {
        Motion m = BvhReader.read(Path.of("testdata/demo_contact.bvh")).motion();
        Morphology morphology = Morphology.identity(m.skeleton()).scaled(List.of(MorphologySpec.parse("shoulders=0.7")));
        DgpRun run = DistanceRetargeting.of(DgpSettings.defaults(), AngleTransfer.of(RootTranslation.COPY, 1))
                .run(m, morphology, i -> { });
        List<ContactKept> contacts = RunReport.contacts(m, run, ContactOptions.defaults());
        assertTrue(contacts.size() >= 3, "the demo clip has hand-hand and hand-head contacts: " + contacts.size());
        double height = m.skeleton().height();
        double dgp = RunReport.meanContactError(contacts, false);
        double transfer = RunReport.meanContactError(contacts, true);
        assertTrue(dgp < 0.005 * height, "dgp contact error " + dgp);
        assertTrue(dgp < transfer / 5, "dgp " + dgp + " vs transfer " + transfer);
        // with the paper's targets at the contacts (no contact pairs) the residual is below half the
        // transfer's; the contact pairs ask for the source's distances instead, which the residual
        // (measured against the paper's τ̂/τ · d) counts as error: they trade some of it for contacts
        DgpRun paperTargets = DistanceRetargeting.of(DgpSettings.defaults().withContactWeight(0),
                AngleTransfer.of(RootTranslation.COPY, 1)).run(m, morphology, i -> { });
        RunSummary withoutPairs = paperTargets.summary();
        assertTrue(withoutPairs.residual() < 0.5 * withoutPairs.transferResidual(), withoutPairs.toString());
        RunSummary s = run.summary();
        assertTrue(s.residual() < 0.65 * s.transferResidual(), s.toString());
        double dgpWithoutPairs = RunReport.meanContactError(RunReport.contacts(m, paperTargets, ContactOptions.defaults()),
                false);
        assertTrue(dgp < 0.25 * dgpWithoutPairs, "contact error " + dgp + " with the pairs, " + dgpWithoutPairs
                + " without");
    }

    @ParameterizedTest(name = "{0} shoulders {1} steps {2}")
    @CsvSource({
        "cmu/13_26_gzcommon.bvh, 0.7, 1", "cmu/13_26_gzcommon.bvh, 1.3, 1", "cmu/13_26_gzcommon.bvh, 0.5, 5",
        "cmu/05_20.bvh, 0.7, 1", "cmu/05_20.bvh, 1.3, 1", "cmu/05_20.bvh, 0.5, 5"})
    void residualBelowTransferAndNoJitter(String file, double factor, int steps) {
        Path p = SharedBvhData.file(file);
        Motion m = BvhReader.read(p).motion().frames(0, 400);
        Morphology morphology = Morphology.identity(m.skeleton()).scaled(List.of(
                new MorphologySpec("LeftShoulder", factor), new MorphologySpec("RightShoulder", factor)));
        DgpRun run = DistanceRetargeting.of(DgpSettings.defaults().withSteps(steps),
                AngleTransfer.of(RootTranslation.COPY, 1)).run(m, morphology, i -> { });
        RunSummary s = run.summary();
        assertTrue(s.residual() < s.transferResidual(), s.toString());
        assertTrue(s.accelerationRatio() <= 1.25, s.toString());
        assertTrue(s.maxBoneLengthError() <= 1e-9 * m.skeleton().height(), s.toString());
    }
}
