package io.github.iksolver.viewer;

import org.junit.jupiter.api.Test;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

class BoneAssetTest {
    @Test
    void theCommittedBoneModelIsWhatOurGeneratorWrites() throws IOException {
        String committed = Files.readString(Path.of("assets/Bone.obj"), StandardCharsets.US_ASCII);
        assertEquals(BoneModelGenerator.generate(), committed,
                "regenerate with: java -cp target/test-classes io.github.iksolver.viewer.BoneModelGenerator "
                        + "assets/Bone.obj");
    }

    @Test
    void theBoneIsClosedAndFacesOutward() {
        Mesh bone = new Mesh("Bone.obj");
        float[] p = bone.positions();
        int[] t = bone.triangles();
        // For a closed outward-wound surface, the divergence theorem gives a positive volume.
        double volume = 0;
        for (int i = 0; i < t.length; i += 3) {
            int a = 3 * t[i];
            int b = 3 * t[i + 1];
            int c = 3 * t[i + 2];
            volume += (p[a] * (p[b + 1] * p[c + 2] - p[b + 2] * p[c + 1])
                    - p[a + 1] * (p[b] * p[c + 2] - p[b + 2] * p[c])
                    + p[a + 2] * (p[b] * p[c + 1] - p[b + 1] * p[c])) / 6;
        }
        double ball = 4.0 / 3 * Math.PI * Math.pow(BoneModelGenerator.BALL_RADIUS, 3);
        assertTrue(volume > 0.8 * ball, "volume " + volume);
    }
}
