"""The instruction importer (PLANIMPORTER): how-to URL or text -> formal instructions."""
