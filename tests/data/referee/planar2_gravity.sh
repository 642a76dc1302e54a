#!/bin/sh
# An engine under test in awk, for the referee's protocol tests (no Python): the
# closed-form gravity torques of models/synthetic/planar2.urdf,
#   tau1 = -g [(m1 lc1 + m2 l1) cos q1 + m2 lc2 cos(q1 + q2)],  tau2 = -g m2 lc2 cos(q1 + q2),
# with m1 = 2, lc1 = 0.25, l1 = 0.5, lc2 = 0.2 and m2 = 1.5 times the first argument
# (1000: the mass read in grams).
scale=${1:-1}
read -r hello
echo '{"name": "planar2 in awk", "computes": ["g"]}'
# One awk per request: awk may buffer its input, and the protocol is a dialogue.
while IFS= read -r line; do
    printf '%s\n' "$line" | awk -v s="$scale" '{
        match($0, /"id":[0-9]+/); id = substr($0, RSTART + 5, RLENGTH - 5)
        match($0, /"q":\[[^]]*\]/); split(substr($0, RSTART + 5, RLENGTH - 6), q, ",")
        m2 = 1.5 * s; c1 = cos(q[1]); c12 = cos(q[1] + q[2])
        printf "{\"id\": %s, \"value\": [%.17g, %.17g]}\n", id, -9.81 * ((0.5 + m2 * 0.5) * c1 + m2 * 0.2 * c12), -9.81 * m2 * 0.2 * c12
    }'
done
