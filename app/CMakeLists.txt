# The app comes with its own issue; until then nothing is built here.
