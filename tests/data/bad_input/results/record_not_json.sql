UPDATE mbm_runs SET record = '{not json';
