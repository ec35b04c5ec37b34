# Tests of the reward-term plugins.
