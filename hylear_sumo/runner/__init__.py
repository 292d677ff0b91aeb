"""Episodes, batches of them, executors and the results store."""
