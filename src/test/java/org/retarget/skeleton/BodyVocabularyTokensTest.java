package org.retarget.skeleton;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.SharedBvhData;

/** The joint-name tokens against their definition by regular expressions, on every real joint name. */
class BodyVocabularyTokensTest {

    /** The definition: split at non-alphanumerics, then at camelCase humps; leading zeros of all-digit tokens dropped. */
    private static List<String> byRegularExpressions(String name) {
        String s = name.substring(name.lastIndexOf(':') + 1);
        List<String> tokens = new ArrayList<>();
        for (String part : s.split("[^A-Za-z0-9]+")) {
            for (String t : part.split("(?<=[a-z0-9])(?=[A-Z])|(?<=[A-Z])(?=[A-Z][a-z])")) {
                String lower = t.toLowerCase(Locale.ROOT);
                if (!lower.isEmpty()) {
                    tokens.add(lower.matches("0+[0-9]+") ? lower.replaceFirst("^0+", "") : lower);
                }
            }
        }
        return tokens;
    }

    @Test
    void namesMadeToTripTheSplitTokeniseAsTheDefinitionSays() {
        for (String name : List.of("", ":", "a", "A", "_", "__x__", "index_01", "Index001", "00", "0", "007b", "b007",
                "LeftHandIndex01", "mixamorig1:LeftForeArm", "ns:sub:RightUpLeg_End", "CC_Base_L_Calf", "lShldr",
                "HTMLParser", "ABCdef", "ABC", "aBC", "a1B", "A1b", "Ab1C", "l_low_leg", "Bip01 R Clavicle",
                "Ünïcode Joint", "x\u00e9Y", "R_ARM-02.twist", "upperleg01", "HeadTop_End")) {
            assertEquals(byRegularExpressions(name), BodyVocabulary.rawTokens(name), name);
        }
        assertEquals(List.of("left", "hand", "index", "1"), BodyVocabulary.rawTokens("mixamorig:LeftHand_index_01"));
        assertEquals(List.of("html", "parser"), BodyVocabulary.rawTokens("HTMLParser"));
    }

    @Test
    void everyJointNameOfTheSharedFilesTokenisesAsTheDefinitionSays() throws Exception {
        int names = 0;
        for (Path f : SharedBvhData.files("cmu", "other")) {
            Skeleton s = BvhReader.read(f).motion().skeleton();
            for (int v = 0; v < s.vertexCount(); v++) {
                assertEquals(byRegularExpressions(s.name(v)), BodyVocabulary.rawTokens(s.name(v)), f + ": " + s.name(v));
                names++;
            }
        }
        assertTrue(names > 1000, names + " joint names");
    }

    @Test
    void theTokenCacheIgnoresNamespacesAndStaysBounded() {
        BodyVocabulary table = BodyVocabulary.TABLE;
        assertEquals(table.tokens("LeftForeArm"), table.tokens("mixamorig7:LeftForeArm"));
        for (int i = 0; i < BodyVocabulary.CACHE_LIMIT + 100; i++) {
            table.tokens("rig" + i + ":Joint" + i);
            assertTrue(table.cachedNames() <= BodyVocabulary.CACHE_LIMIT, "after " + i + " names");
        }
        assertEquals(List.of("joint", "5"), table.tokens("other:Joint_05"));
    }
}
