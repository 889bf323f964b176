package io.github.iksolver.ik;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.testing.RandomChains;
import org.junit.jupiter.api.Test;

import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertTrue;

/** Success rates of the default DLS solver on random 3D chains, from the zero pose. */
class ConvergenceRatesTest {
    private static final double REACH_FRACTION = 1e-4;

    @Test
    void repeatedMoveToTargetReachesAtLeast97PercentOfChainsOfFiveToTwelveBones() {
        Random random = new Random(20191201L);
        int chains = 300;
        int reached = 0;
        for (int c = 0; c < chains; c++) {
            JointSystem system = RandomChains.chain(random, 5 + random.nextInt(8));
            Point3Df target = RandomChains.reachableTarget(random, system);
            system.setDesiredEndEffectorPos(target);
            double allowed = REACH_FRACTION * system.getMaxReach();
            for (int step = 0; step < 2000 && system.getError() > allowed; step++) {
                system.moveToTarget();
            }
            if (system.getError() <= allowed) {
                reached++;
            }
        }
        assertTrue(reached >= 0.97 * chains, "reached " + reached + " of " + chains);
    }

    @Test
    void solveReachesAtLeast99PercentOfChainsOfTwoToTwelveBones() {
        Random random = new Random(20191202L);
        int chains = 400;
        int reached = 0;
        for (int c = 0; c < chains; c++) {
            JointSystem system = RandomChains.chain(random, 2 + random.nextInt(11));
            Point3Df target = RandomChains.reachableTarget(random, system);
            system.setDesiredEndEffectorPos(target);
            SolveResult result = system.solve();
            assertTrue(result.iterations() > 0, "the zero pose is not already at a random target");
            if (result.converged() && system.getError() <= REACH_FRACTION * system.getMaxReach()) {
                reached++;
            }
        }
        assertTrue(reached >= 0.99 * chains, "reached " + reached + " of " + chains);
    }
}
