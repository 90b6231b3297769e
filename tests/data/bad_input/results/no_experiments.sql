DELETE FROM experiments;
