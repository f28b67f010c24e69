package org.retarget.analysis;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.retarget.bvh.SharedBvhData;
import org.retarget.represent.AncestorRule;
import org.retarget.skeleton.Motion;

class NaturalnessTest {

    @Test
    void aMotionAgainstADatabaseOfAllItsFramesIsNatural() {
        String file = DatabaseSamplerTest.FILES.get(1);
        AngleDatabase db = DatabaseSamplerTest.sample(new SamplingOptions(1.0, 1, 1, 2, AncestorRule.SKIP_ZERO_LENGTH),
                List.of(file));
        Motion m = SharedBvhData.motion(file);
        Naturalness.Report r = Naturalness.check(m, db, 0.05);
        assertEquals(m.frameCount(), r.frames());
        assertEquals(0, r.framesAnyNever());
        for (Naturalness.Joint j : r.joints()) {
            assertTrue(j.inDatabase());
            assertEquals(0, j.never(), j.joint());
            assertTrue(j.rareShare() <= 0.05 + 1e-12, j.joint() + " rare " + j.rareShare());
        }
        assertEquals(0.0, Naturalness.check(m, db, 0.0).meanUnnaturalShare());
    }

    @Test
    void aMotionAgainstAnotherMotionsDatabaseIsLessNatural() {
        AngleDatabase walk = DatabaseSamplerTest.sample(new SamplingOptions(1.0, 1, 1, 2,
                AncestorRule.SKIP_ZERO_LENGTH), DatabaseSamplerTest.FILES.subList(0, 1));
        Motion other = SharedBvhData.motion(DatabaseSamplerTest.FILES.get(1));
        Naturalness.Report r = Naturalness.check(other, walk, 0.0);
        assertTrue(r.meanNeverShare() > 0.5, "a 25-frame database visits few bins: " + r.meanNeverShare());
        // coarser bins: fewer never-visited frames
        Naturalness.Report coarse = Naturalness.check(other, walk, 0.0, 5);
        assertTrue(coarse.meanNeverShare() < r.meanNeverShare());
        for (Naturalness.Joint j : coarse.joints()) {
            assertTrue(j.neverShare() >= 0 && j.neverShare() <= 1);
        }
    }

    @Test
    void meansAreOverTheJointsTheDatabaseKnows() {
        Naturalness.Report r = new Naturalness.Report(List.of(new Naturalness.Joint("a", 10, 2, 1, true, 0),
                new Naturalness.Joint("b", 4, 0, 2, true, 0), new Naturalness.Joint("c", 0, 0, 0, false, 0)), 10, 3);
        assertEquals(0.4, r.meanUnnaturalShare(), 1e-15);
        assertEquals(0.1, r.meanNeverShare(), 1e-15);
        assertTrue(Double.isNaN(new Naturalness.Report(List.of(), 0, 0).meanNeverShare()));
    }
}
