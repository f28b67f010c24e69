package org.retarget.cli;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

/** Tiny hand-written BVH files for command tests. */
final class Fixtures {
    private Fixtures() {
    }

    /** Hips → Chest → (LeftShoulder → LeftArm → End, Head → End); Hips → LeftUpLeg → End; 2 frames. */
    static final String SMALL = """
            HIERARCHY
            ROOT Hips
            {
              OFFSET 0 0 0
              CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation
              JOINT Chest
              {
                OFFSET 0 5 0
                CHANNELS 3 Zrotation Yrotation Xrotation
                JOINT LeftShoulder
                {
                  OFFSET 1 1 0
                  CHANNELS 3 Zrotation Yrotation Xrotation
                  JOINT LeftArm
                  {
                    OFFSET 2 0 0
                    CHANNELS 3 Zrotation Yrotation Xrotation
                    End Site
                    {
                      OFFSET 3 0 0
                    }
                  }
                }
                JOINT Head
                {
                  OFFSET 0 2 0
                  CHANNELS 3 Zrotation Yrotation Xrotation
                  End Site
                  {
                    OFFSET 0 1 0
                  }
                }
              }
              JOINT LeftUpLeg
              {
                OFFSET 1 -1 0
                CHANNELS 3 Zrotation Yrotation Xrotation
                End Site
                {
                  OFFSET 0 -8 0
                }
              }
            }
            MOTION
            Frames: 2
            Frame Time: 0.0333333
            0.5 9 -1.25 10 20 30 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15
            0.75 9.5 -1.5 11 21 31 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16
            """;

    static Path write(Path dir, String name, String content) throws IOException {
        Path p = dir.resolve(name);
        Files.writeString(p, content);
        return p;
    }
}
