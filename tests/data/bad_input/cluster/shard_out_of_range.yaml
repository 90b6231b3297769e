shard: 3/2
