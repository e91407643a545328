"""A fake RoboSense unit: scenes, ray casting, real MSOP/DIFOP packets out."""
