shard: two
