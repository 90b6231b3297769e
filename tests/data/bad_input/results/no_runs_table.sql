DROP VIEW bestPlannerConfigsPerExperiment; DROP VIEW bestPlannerConfigs; DROP TABLE progress; DROP TABLE mbm_runs; DROP TABLE runs;
